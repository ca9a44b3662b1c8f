"""The push button: mounted, its cap on a preloaded spring, pressed past 3 mm."""

import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.success import ButtonPressed, SuccessProgress
from tests.sim.fixture_helpers import apply_joint_force, set_joint, shipped_scene, verdict

SLIDE = "push_button/cap/slide"


def _depth(scene: BuiltScene) -> float:
    return float(scene.data.qpos[scene.model.jnt_qposadr[scene.model.joint(SLIDE).id]])


def test_the_fixture_data() -> None:
    spec = load_object_library().get("push_button")
    assert spec.body == "mounted" and spec.parts == ("base", "cap")
    assert spec.fixture is not None and spec.fixture.kind == "push_button"


def test_the_scene_loads_and_the_button_rests_up() -> None:
    scene = shipped_scene("functional_press", seed=5)
    scene.settle(1.0)
    assert abs(_depth(scene)) < 0.0003
    assert not scene.spec.success[0].predicate.evaluate(scene).passed


def test_the_predicate_flips_at_three_millimetres() -> None:
    scene = shipped_scene("functional_press")
    predicate = ButtonPressed("push_button")
    set_joint(scene, SLIDE, 0.0029)
    assert verdict(predicate.evaluate(scene)) == (False, pytest.approx(0.0029))
    set_joint(scene, SLIDE, 0.0031)
    result = predicate.evaluate(scene)
    assert verdict(result) == (True, pytest.approx(0.0031))
    assert (result.threshold, result.unit) == (pytest.approx(0.003), "m")


def test_a_push_presses_it_and_the_spring_returns_it() -> None:
    scene = shipped_scene("functional_press")
    predicate = ButtonPressed("push_button")
    apply_joint_force(scene, SLIDE, 1.5, 0.3)   # 1 N preload + 300 N/m: 1.7 mm
    assert not predicate.evaluate(scene).passed
    scene.data.qfrc_applied[scene.model.joint(SLIDE).dofadr[0]] = 2.5
    scene.settle(0.3)
    assert _depth(scene) == pytest.approx((2.5 + 0.01 * 9.81 - 1.0) / 300.0, abs=0.0001)
    progress = SuccessProgress.start(predicate).advance(scene)
    assert predicate.evaluate(scene).passed and progress.result().passed
    scene.data.qfrc_applied[:] = 0.0
    scene.settle(0.3)
    assert abs(_depth(scene)) < 0.0003
    assert not predicate.evaluate(scene).passed
    assert progress.advance(scene).result().passed       # latched: it was pressed
