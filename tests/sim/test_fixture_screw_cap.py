"""The screw bottle: mounted, its cap on a friction hinge, unscrewed past 90 deg."""

import math

import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.success import CapTurned, PredicateWorldError
from tests.sim.fixture_helpers import (
    apply_joint_force,
    set_joint,
    shipped_scene,
    verdict,
)

HINGE = "screw_bottle/cap/hinge"


def _angle(scene: BuiltScene) -> float:
    return math.degrees(float(scene.data.qpos[scene.model.jnt_qposadr[
        scene.model.joint(HINGE).id]]))


def test_the_fixture_data() -> None:
    spec = load_object_library().get("screw_bottle")
    assert spec.body == "mounted" and "cap" in spec.parts
    assert spec.fixture is not None and spec.fixture.kind == "screw_cap"
    assert math.degrees(spec.fixture.unscrew_angle) == pytest.approx(90.0)


def test_the_scene_loads_and_the_cap_stays_closed() -> None:
    scene = shipped_scene("functional_unscrew", seed=3)
    assert "screw_bottle/cap" in scene.instance("screw_bottle").geoms
    scene.settle(1.0)
    assert abs(_angle(scene)) < 0.1
    result = scene.spec.success[0].predicate.evaluate(scene)
    assert result.name == "cap_turned" and not result.passed


def test_the_predicate_flips_at_ninety_degrees() -> None:
    scene = shipped_scene("functional_unscrew")
    predicate = CapTurned("screw_bottle")
    set_joint(scene, HINGE, math.radians(89.0))
    assert verdict(predicate.evaluate(scene)) == (False, pytest.approx(89.0))
    set_joint(scene, HINGE, math.radians(91.0))
    result = predicate.evaluate(scene)
    assert verdict(result) == (True, pytest.approx(91.0))
    assert (result.threshold, result.unit, result.comparison) == (pytest.approx(90.0), "deg",
                                                                  ">=")


def test_friction_holds_a_small_torque_and_a_turn_unscrews_it() -> None:
    scene = shipped_scene("functional_unscrew")
    apply_joint_force(scene, HINGE, 0.02, 0.3)      # below the 0.03 N m thread friction
    assert abs(_angle(scene)) < 0.5
    apply_joint_force(scene, HINGE, 0.06, 0.5)      # a wrist's twist
    scene.settle(1.0)                               # friction stops it, and keeps it
    turned = _angle(scene)
    assert turned > 90.0
    scene.settle(0.3)
    assert _angle(scene) == pytest.approx(turned, abs=0.2)
    assert CapTurned("screw_bottle").evaluate(scene).passed


def test_a_world_without_the_bottle_is_an_error() -> None:
    scene = shipped_scene("functional_press")
    with pytest.raises(PredicateWorldError, match=r"^success predicate 'cap_turned': the world "
                       r"has no 'screw_bottle'; it has: push_button, yellow_lego$"):
        CapTurned("screw_bottle").evaluate(scene)
