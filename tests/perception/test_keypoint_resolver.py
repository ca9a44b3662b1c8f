"""The keypoint resolver on the suites' objects (exact clouds of the simulated world): the
shipped contracts' descriptions grounded on the parts they name, found from geometry and
colour alone, checked against the object library's part geometry (which only tests read);
grasps wider than the opening refused, words it does not know reported."""

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_resolver import (
    KeypointResolver,
    KeypointUnresolved,
    ResolvedKeypoint,
)
from maniskill.sim.geom_cloud import part_cloud, sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec


@pytest.fixture(scope="module")
def scenes() -> dict[str, BuiltScene]:
    objects = load_object_library()
    names = ("pick_place_lego", "pick_place_toy", "pick_place_tool", "pick_place_bottle_cup",
             "pick_place_bowl")
    return {n: build_scene(load_scene_spec(find_scene(n), objects), 0, objects) for n in names}


def _contract(library: SkillLibrary, artifacts: Path, obj: str,
              hints: tuple[str, ...]) -> dict[str, Any]:
    request = request_for_step(library, "Grasp", obj, meta="Pick", index=0, hints=hints)
    contract: dict[str, Any] = fill(request, library, OfflineAgent(), artifacts).document[
        "spec"]["contract"]
    return contract


def _resolve(scene: BuiltScene, obj: str, contract: dict[str, Any]) -> list[ResolvedKeypoint]:
    cloud = sample_cloud(scene, scene.instance(obj))
    return KeypointResolver().resolve(contract["keypoints"], {"held": cloud},
                                      {"held": [obj.replace("_", " ")]})


def _distance(point: np.ndarray, cloud: ColouredCloud) -> float:
    return float(np.linalg.norm(cloud.points - point, axis=1).min())


@pytest.mark.parametrize(("scene", "obj", "hints", "part"), [
    ("pick_place_lego", "lego_tower", ("yellow part",), "yellow_part"),
    ("pick_place_toy", "penguin", ("head",), "head"),
    ("pick_place_toy", "rubber_duck", ("head",), "head"),
    ("pick_place_tool", "red_screwdriver", ("handle",), "handle"),
    ("pick_place_tool", "wrench", ("handle",), "handle"),
    ("pick_place_bottle_cup", "white_mug", ("handle",), "handle"),
    ("pick_place_bowl", "red_bowl", (), "wall"),
])
def test_a_part_directed_grasp_lands_on_the_named_part(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path, scene: str,
        obj: str, hints: tuple[str, ...], part: str) -> None:
    contract = _contract(library, artifacts, obj.replace("_", " "), hints)
    resolved = _resolve(scenes[scene], obj, contract)
    truth = part_cloud(scenes[scene], scenes[scene].instance(obj), part)
    assert [r.keypoint.label for r in resolved] == ["grasp_left", "grasp_right"]
    for r in resolved:
        assert _distance(r.keypoint.position, truth) <= 0.002, (r.keypoint.label, r.evidence)
        assert not r.evidence.fell_back
    span = np.linalg.norm(resolved[0].keypoint.position - resolved[1].keypoint.position)
    assert 0.0 < span <= 0.09  # within the opening less its margin


def test_a_bowl_is_pinched_across_its_wall_not_spanned(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path) -> None:
    resolved = _resolve(scenes["pick_place_bowl"], "white_bowl",
                        _contract(library, artifacts, "white bowl", ()))
    inner, outer = (r.keypoint for r in resolved)
    assert np.linalg.norm(inner.position - outer.position) < 0.02  # the wall, not 18 cm
    assert inner.normal is not None and outer.normal is not None
    assert float(np.dot(inner.normal[:2], outer.normal[:2])) < 0.0  # opposite faces
    assert abs(float(inner.position[2] - outer.position[2])) < 0.005  # across, not down it
    assert [s[0] for s in resolved[0].evidence.steps] == [
        "the rim", "the inner face", "nearest the robot"]


def test_a_side_grasp_at_a_third_of_the_bottle_and_its_opposite_point(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path) -> None:
    scene = scenes["pick_place_bottle_cup"]
    resolved = _resolve(scene, "green_bottle", _contract(library, artifacts, "green bottle", ()))
    near, far = (r.keypoint.position for r in resolved)
    cloud = sample_cloud(scene, scene.instance("green_bottle"))
    bottom, top = float(cloud.points[:, 2].min()), float(cloud.points[:, 2].max())
    assert near[2] - bottom == pytest.approx((top - bottom) / 3, abs=0.007)
    assert far[2] == pytest.approx(near[2], abs=0.004)
    assert np.linalg.norm(far[:2]) > np.linalg.norm(near[:2])  # across, away from the robot
    assert np.linalg.norm(far - near) == pytest.approx(0.05, abs=0.004)  # its diameter


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_brick_is_grasped_across_its_narrow_width_however_it_lies(
        library: SkillLibrary, artifacts: Path, seed: int) -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_lego"), objects), seed, objects)
    resolved = _resolve(scene, "red_lego", _contract(library, artifacts, "red lego", ()))
    left, right = (r.keypoint for r in resolved)
    assert np.linalg.norm(left.position - right.position) == pytest.approx(0.0316, abs=0.003)
    assert left.normal is not None and float(np.dot(left.normal, right.normal)) < -0.9


def test_a_pinch_under_a_cloth_of_one_layer_is_refused(
        library: SkillLibrary, artifacts: Path) -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_cable_towel"), objects), 0,
                        objects)
    with pytest.raises(KeypointUnresolved) as caught:
        _resolve(scene, "blue_towel", _contract(library, artifacts, "blue towel", ()))
    assert str(caught.value) == ("keypoint grasp_right: no point of 'blue_towel' is under the "
                                 "reference but the reference itself (one layer)")


def test_a_grasp_wider_than_the_opening_is_refused_with_the_width(
        scenes: dict[str, BuiltScene]) -> None:
    scene = scenes["pick_place_bowl"]
    cloud = sample_cloud(scene, scene.instance("white_bowl"))
    across = {"grasp_left": {"role": "held", "description": "the point of the white bowl's "
                             "rim farthest to the left, seen from the robot"},
              "grasp_right": {"role": "held", "description": "the point of the white bowl's "
                              "rim opposite grasp_left"}}
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(across, {"held": cloud}, {"held": ["white bowl"]})
    assert caught.value.label == "grasp_right"
    assert caught.value.why.startswith("the grasp spans 1")
    assert caught.value.why.endswith(" mm, more than the opening 100 mm less 10 mm")


def test_words_it_does_not_know_are_a_warning_and_an_empty_cloud_an_error(
        scenes: dict[str, BuiltScene]) -> None:
    scene = scenes["pick_place_lego"]
    cloud = sample_cloud(scene, scene.instance("red_lego"))
    odd = {"press_point": {"role": "held", "description": "the shiny bit at the centre of "
                           "the red lego's top"}}
    (resolved,) = KeypointResolver().resolve(odd, {"held": cloud}, {"held": ["red lego"]})
    assert resolved.evidence.warnings == ("words not understood: shiny, bit",)
    empty = ColouredCloud("red_lego", np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(odd, {"held": empty}, {"held": ["red lego"]})
    assert str(caught.value) == "keypoint press_point: the cloud of 'red_lego' is empty"
