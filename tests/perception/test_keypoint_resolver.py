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
from maniskill.perception.keypoint_records import KeypointUnresolved, ResolvedKeypoint
from maniskill.perception.keypoint_resolver import KeypointResolver
from maniskill.perception.normal_constraint import NormalConstraint
from maniskill.sim.geom_cloud import part_cloud, sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec


@pytest.fixture(scope="module")
def scenes() -> dict[str, BuiltScene]:
    objects = load_object_library()
    names = ("pick_place_lego", "pick_place_toy", "pick_place_tool", "pick_place_bottle_cup",
             "pick_place_bowl", "functional_pour")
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


def test_a_bottle_is_pinched_across_its_cap_from_above(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path) -> None:
    # The green bottle: 108 mm tall, its cap 25.3 mm across on a 22 mm neck.
    scene = scenes["pick_place_bottle_cup"]
    resolved = _resolve(scene, "green_bottle", _contract(library, artifacts, "green bottle", ()))
    left, right = (r.keypoint.position for r in resolved)
    cloud = sample_cloud(scene, scene.instance("green_bottle"))
    cap = part_cloud(scene, scene.instance("green_bottle"), "cap")
    assert _distance(left, cap) < 0.003 and _distance(right, cap) < 0.003  # a sample apart
    assert right[2] == pytest.approx(left[2], abs=0.004)
    assert float(np.linalg.norm(left - right)) == pytest.approx(0.0253, abs=0.002)
    assert float(cloud.points[:, 2].max()) - left[2] < 0.012  # the cap, not the neck


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_brick_is_grasped_across_its_narrow_width_however_it_lies(
        library: SkillLibrary, artifacts: Path, seed: int) -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_lego"), objects), seed, objects)
    resolved = _resolve(scene, "red_lego", _contract(library, artifacts, "red lego", ()))
    left, right = (r.keypoint for r in resolved)
    assert np.linalg.norm(left.position - right.position) == pytest.approx(0.0316, abs=0.003)
    assert left.normal is not None and float(np.dot(left.normal, right.normal)) < -0.9


@pytest.mark.parametrize("seed", [0, 2])
def test_a_towel_is_pinched_on_its_top_from_the_middle_of_its_side_nearest_the_robot(
        library: SkillLibrary, artifacts: Path, seed: int) -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_cable_towel"), objects), seed,
                        objects)
    left, right = _resolve(scene, "blue_towel", _contract(library, artifacts, "blue towel", ()))
    cloud = sample_cloud(scene, scene.instance("blue_towel"))
    top = float(cloud.points[:, 2].max())
    for contact in (left.keypoint, right.keypoint):
        assert contact.position[2] == pytest.approx(top, abs=0.001)
        assert contact.normal is not None and contact.normal[2] == 1.0
    # The middle of the side nearest the robot (7 vertices of the 7 x 7 grid), not its corner.
    assert ("the side nearest the robot", 7) in left.evidence.steps
    side = cloud.points[cloud.points[:, 2] > top - 0.001]
    reach = np.linalg.norm(side[:, :2], axis=1)
    assert reach.min() < np.linalg.norm(left.keypoint.position[:2]) < reach.min() + 0.06
    # At least two finger-widths farther out: the next vertex of the 35 mm grid that far
    # (a diagonal step, or two straight ones), well inside the 90 mm the hand may span.
    span = right.keypoint.position - left.keypoint.position
    assert 0.04 <= float(np.linalg.norm(span)) <= 0.071
    assert float(span[:2] @ left.keypoint.position[:2]) > 0.0


def test_a_fold_pins_the_far_edge_of_the_left_half_and_pinches_the_right_edge(
        library: SkillLibrary, artifacts: Path) -> None:
    # functional_fold: the 10 x 10 towel (24 mm spacing) at (0.42, 0), its edges 0.108 m
    # from its centre: the arms work side by side, the pin clear of where the fold ends.
    scene = build_scene(load_scene_spec(find_scene("functional_fold")), 0)
    cloud = sample_cloud(scene, scene.instance("fold_towel"))
    names = {"held": ["towel"], "target": ["towel"]}
    contracts = {skill: fill(request_for_step(library, skill, "towel", meta="Fold"), library,
                             OfflineAgent(), artifacts).document["spec"]["contract"]
                 for skill in ("Press", "Grasp")}
    (pin,) = KeypointResolver().resolve(contracts["Press"]["keypoints"], {"target": cloud},
                                        names)
    assert pin.evidence.steps[1:] == (("on its left half", 50), ("farthest from the robot", 2))
    assert pin.keypoint.position[0] == pytest.approx(0.528, abs=0.004)  # the far edge
    assert 0.0 < pin.keypoint.position[1] < 0.108  # on the left half
    left, right = (r.keypoint for r in KeypointResolver().resolve(
        contracts["Grasp"]["keypoints"], {"held": cloud}, names))
    assert left.position[1] == pytest.approx(-0.108, abs=0.004)  # the right edge
    assert 0.04 <= right.position[1] - left.position[1] <= 0.06  # two finger-widths in


def test_a_pinch_under_a_sheet_of_one_layer_is_refused() -> None:
    cloud = _plate(np.tile([0.0, 0.0, 1.0], (81, 1)))
    pinch = {"grasp_left": {"role": "held", "description": "the point of the top nearest the "
                            "robot"},
             "grasp_right": {"role": "held", "description": "the point under grasp_left"}}
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(pinch, {"held": cloud}, {"held": ["plate"]})
    assert str(caught.value) == ("keypoint grasp_right: no point of 'plate' is under the "
                                 "reference but the reference itself (one layer)")


ACROSS = {"grasp_left": {"role": "held", "description": "the point of the {o}'s rim farthest "
                         "to the left, seen from the robot"},
          "grasp_right": {"role": "held", "description": "the point of the {o}'s rim opposite "
                          "grasp_left"}}


def _across(name: str) -> dict[str, dict[str, str]]:
    return {k: {**v, "description": v["description"].replace("{o}", name)}
            for k, v in ACROSS.items()}


def test_a_container_too_wide_for_the_opening_is_pinched_by_its_wall_and_said(
        scenes: dict[str, BuiltScene]) -> None:
    scene = scenes["pick_place_bowl"]
    cloud = sample_cloud(scene, scene.instance("white_bowl"))
    left, right = KeypointResolver().resolve(_across("white bowl"), {"held": cloud},
                                             {"held": ["white bowl"]})
    assert np.linalg.norm(left.keypoint.position - right.keypoint.position) < 0.02
    assert left.keypoint.normal is not None and right.keypoint.normal is not None
    assert float(np.dot(left.keypoint.normal[:2], right.keypoint.normal[:2])) < 0.0
    (warning,) = right.evidence.warnings
    assert warning.startswith("the grasp across spans 1")
    assert warning.endswith(" mm, more than the opening 100 mm less 10 mm: its wall pinched at "
                            "grasp_left instead (the point of the same rim section on the "
                            "inner face, opposite grasp_left)")


def test_a_solid_too_wide_for_the_opening_is_refused_with_the_width() -> None:
    # A solid puck 12 cm across: a rim, but no inner face to pinch it by.
    angles = np.linspace(0.0, 2 * np.pi, 90, endpoint=False)
    ring = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(90)])
    side = np.vstack([[0.4, 0.0, z] + 0.06 * ring for z in np.linspace(0.75, 0.78, 7)])
    top = np.array([[0.4 + r * c, r * s, 0.78] for r in np.linspace(0.0, 0.058, 12)
                    for c, s in zip(np.cos(angles), np.sin(angles), strict=True)])
    normals = np.vstack([np.tile(ring, (7, 1)), np.tile([0.0, 0.0, 1.0], (len(top), 1))])
    points = np.vstack([side, top])
    cloud = ColouredCloud("puck", points, normals, np.full_like(points, 0.5))
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(_across("puck"), {"held": cloud}, {"held": ["puck"]})
    assert caught.value.label == "grasp_right"
    assert caught.value.why.startswith("the grasp spans 12")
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
    points = np.array([[0.4, 0.0, 0.76], [np.nan, 0.0, 0.76], [0.41, 0.0, 0.76]])
    broken = ColouredCloud("red_lego", points, np.tile([0.0, 0.0, 1.0], (3, 1)),
                           np.zeros((3, 3)))
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(odd, {"held": broken}, {"held": ["red lego"]})
    assert str(caught.value) == (
        "keypoint press_point: 1 of the 3 points of 'red_lego' are NaN or infinite")


def _plate(normals: np.ndarray, layers: int = 1) -> ColouredCloud:
    """A 4 x 4 cm plate of points 5 mm apart at z = 0.8 (`layers` of it, 1 cm apart,
    lower ones below), with `normals` per point of one layer (the others face up)."""
    u, v = np.meshgrid(np.linspace(0.3, 0.34, 9), np.linspace(-0.02, 0.02, 9))
    top = np.column_stack([u.ravel(), v.ravel(), np.full(u.size, 0.8)])
    points = np.vstack([top - [0.0, 0.0, 0.01 * k] for k in range(layers)])
    up = np.tile([0.0, 0.0, 1.0], (len(top) * (layers - 1), 1))
    return ColouredCloud("plate", points, np.vstack([normals, up]), np.ones_like(points))


def _tilted(degrees: float) -> np.ndarray:
    return np.array([np.sin(np.radians(degrees)), 0.0, np.cos(np.radians(degrees))])


PRESS = {"press_point": {"role": "target", "description": "the top of the plate"}}
UPRIGHT_15 = NormalConstraint("upright", 15.0)


def test_a_press_point_whose_nearest_candidate_fails_the_constraint_is_replaced() -> None:
    normals = np.tile([0.0, 0.0, 1.0], (81, 1))
    normals[40] = _tilted(30.0)  # the point nearest the plate's mean
    cloud = _plate(normals)
    names = {"target": ["plate"]}
    (unchecked,) = KeypointResolver().resolve(PRESS, {"target": cloud}, names)
    assert np.allclose(unchecked.keypoint.position, cloud.points[40])  # as before
    assert (unchecked.evidence.normal_angle_deg, unchecked.evidence.rejected) == (None, 0)
    (checked,) = KeypointResolver().resolve(PRESS, {"target": cloud}, names,
                                            normal_constraint=UPRIGHT_15)
    position = checked.keypoint.position
    assert np.linalg.norm(position - cloud.points[40]) == pytest.approx(0.005)  # the next
    assert checked.keypoint.normal is not None and checked.keypoint.normal[2] == 1.0
    assert (checked.evidence.normal_angle_deg, checked.evidence.rejected) == (0.0, 1)


def test_no_candidate_passing_names_the_keypoint_the_constraint_and_the_best_angle() -> None:
    tilts = np.linspace(31.2, 40.0, 81)[::-1]  # the best, 31.2°, last and farthest
    cloud = _plate(np.array([_tilted(t) for t in tilts]))
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(PRESS, {"target": cloud}, {"target": ["plate"]},
                                   normal_constraint=UPRIGHT_15)
    assert str(caught.value) == ("keypoint press_point: no candidate's normal is within 15° "
                                 "of upright (best 31.2°)")
    bare = ColouredCloud("plate", cloud.points, np.zeros((81, 3)), cloud.colours)
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(PRESS, {"target": bare}, {"target": ["plate"]},
                                   normal_constraint=UPRIGHT_15)
    assert str(caught.value) == ("keypoint press_point: no candidate's normal is within 15° "
                                 "of upright (none has one)")
    (estimated,) = KeypointResolver(estimate_normals=True).resolve(
        PRESS, {"target": bare}, {"target": ["plate"]}, normal_constraint=UPRIGHT_15)
    assert estimated.keypoint.normal is not None
    assert estimated.keypoint.normal == pytest.approx([0.0, 0.0, 1.0], abs=1e-9)


def test_a_top_down_pinch_whose_closing_line_is_vertical_is_refused() -> None:
    pinch = {"grasp_left": {"role": "held", "description": "the top of the plate"},
             "grasp_right": {"role": "held", "description": "the point of the plate under "
                             "grasp_left"}}
    cloud = _plate(np.tile([0.0, 0.0, 1.0], (81, 1)), layers=2)
    _, right = KeypointResolver().resolve(pinch, {"held": cloud}, {"held": ["plate"]})
    assert right.keypoint.position[2] == pytest.approx(0.79)  # under it, unchecked
    with pytest.raises(KeypointUnresolved) as caught:
        KeypointResolver().resolve(pinch, {"held": cloud}, {"held": ["plate"]},
                                   normal_constraint=NormalConstraint("upright", 20.0))
    assert str(caught.value) == (
        "keypoint grasp_right: no candidate's closing line from grasp_left is within 20° of "
        "level, as an upright grasp's must be (best 90.0°)")


def test_the_unscrew_pivot_on_estimated_normals_is_the_caps_axis() -> None:
    """The turning axis is the pivot's normal: estimated from the bare cloud, it points up."""
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("functional_unscrew"), objects), 0, objects)
    exact = sample_cloud(scene, scene.instance("screw_bottle"))
    bare = ColouredCloud(exact.name, exact.points, np.zeros_like(exact.points), exact.colours)
    turn = {"pivot": {"role": "held", "description": "the centre of the screw bottle's cap's "
                      "top"}}
    (pivot,) = KeypointResolver(estimate_normals=True).resolve(
        turn, {"held": bare}, {"held": ["screw bottle"]},
        normal_constraint=NormalConstraint("upright", 20.0))
    assert pivot.keypoint.normal is not None
    assert float(pivot.keypoint.normal[2]) >= np.cos(np.radians(2.0))
    assert pivot.evidence.normal_angle_deg is not None
    assert pivot.evidence.normal_angle_deg <= 2.0 and pivot.evidence.rejected == 0


def _pair(scene: BuiltScene, obj: str, left: str, right: str) -> list[ResolvedKeypoint]:
    keypoints = {"grasp_left": {"role": "held", "description": left},
                 "grasp_right": {"role": "held", "description": right}}
    cloud = sample_cloud(scene, scene.instance(obj))
    return KeypointResolver().resolve(keypoints, {"held": cloud}, {"held": [obj]})


def test_an_antipodal_point_is_at_the_reference_height(scenes: dict[str, BuiltScene]) -> None:
    left, right = _pair(scenes["pick_place_lego"], "red_lego",
                        "a point on one of the long side faces, across its long axis",
                        "the centre of the opposite long side face, opposite grasp_left")
    # The brick's studs make the faces' middles differ; the pair stays level.
    assert right.keypoint.position[2] == pytest.approx(left.keypoint.position[2], abs=0.002)


def test_the_rim_farthest_to_the_left_is_on_the_outer_face() -> None:
    objects = load_object_library()
    # The leftmost 5 mm slab of a 2 mm wall holds the inner face's points too.
    scene = build_scene(load_scene_spec(find_scene("pick_place_bottle_cup"), objects), 7,
                        objects)
    left, right = _pair(scene, "red_paper_cup", "the point of the rim farthest to the left",
                        "the point of the rim opposite grasp_left")
    assert left.keypoint.normal is not None and left.keypoint.normal[1] > 0.9  # faces left
    span = float(np.linalg.norm(left.keypoint.position - right.keypoint.position))
    assert 0.068 <= span <= 0.072  # across the 7 cm cup, not its 2 mm wall
    (slab, in_slab), (outer, on_outer) = left.evidence.steps[1:3]
    assert (slab, outer) == ("farthest to the left", "on its outer face")
    assert on_outer < in_slab  # the inner face's points dropped


def test_the_left_side_of_a_handle_is_its_long_face_at_its_middle(
        scenes: dict[str, BuiltScene]) -> None:
    scene = scenes["pick_place_tool"]
    left, right = _pair(scene, "red_screwdriver", "a point on the left side of the handle",
                        "the point on the right side of the handle, opposite grasp_left")
    handle = part_cloud(scene, scene.instance("red_screwdriver"), "handle")
    middle = handle.points.mean(axis=0)
    for r in (left, right):
        assert _distance(r.keypoint.position, handle) <= 0.002
        # Within a few mm of the handle's middle along its length, not at an end.
        along = float(np.linalg.norm((r.keypoint.position - middle)[:2]))
        assert along <= 0.016, r.evidence
    span = float(np.linalg.norm(left.keypoint.position - right.keypoint.position))
    assert span == pytest.approx(0.026, abs=0.002)  # across the 26 mm handle


def test_opposite_on_a_round_wall_is_across_its_axis() -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_cone"), objects), 0, objects)
    left, right = _pair(scene, "blue_cone", "the point of the wall nearest the robot, "
                        "a third of the way down from its tip",
                        "the point of the wall farthest from the robot, opposite grasp_left, "
                        "at the same height")
    cloud = sample_cloud(scene, scene.instance("blue_cone"))
    axis = np.median(cloud.points[:, :2], axis=0)
    # The line between the contacts passes within 3 mm of the cone's axis.
    a, b = left.keypoint.position[:2], right.keypoint.position[:2]
    line = (b - a) / np.linalg.norm(b - a)
    offset = (axis - a) - float((axis - a) @ line) * line
    assert float(np.linalg.norm(offset)) <= 0.003


def test_a_part_the_object_lacks_leaves_the_keypoint_unresolved(
        scenes: dict[str, BuiltScene]) -> None:
    with pytest.raises(KeypointUnresolved) as caught:
        _pair(scenes["pick_place_bowl"], "red_bowl", "a point on the left side of the handle",
              "the point opposite grasp_left")
    assert str(caught.value) == "keypoint grasp_left: no point of 'red_bowl' is the handle"
    with pytest.raises(KeypointUnresolved) as caught:
        _pair(scenes["pick_place_bowl"], "red_bowl", "a point on the yellow part",
              "the point opposite grasp_left")
    assert str(caught.value) == "keypoint grasp_left: no point of 'red_bowl' is yellow"


def test_one_side_of_a_lying_rope_is_at_its_equator() -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_cable_towel"), objects), 1,
                        objects)
    scene.settle(0.5)
    left, right = _pair(scene, "red_rope",
                        "a point on one side of the red rope at the middle of its length",
                        "the point on the other side of the red rope, opposite grasp_left")
    cloud = sample_cloud(scene, scene.instance("red_rope"))
    equator = (cloud.points[:, 2].min() + cloud.points[:, 2].max()) / 2
    for r in (left, right):
        assert r.keypoint.normal is not None and abs(float(r.keypoint.normal[2])) < 0.35
        assert abs(float(r.keypoint.position[2]) - equator) <= 0.002


def test_a_top_down_pinch_of_a_mug_handle_closes_across_its_flat_sides() -> None:
    # Layout seed 1 of the bottle-and-cup scene turns the mug's handle off the robot's right.
    # The face of the outer bar looking most to the left was the one toward the mug, under
    # the handle's top bar: a finger there landed on the bar and the jaws closed on nothing
    # (seen at 6431e60's layouts). With room for a finger from above, the pinch takes the
    # handle's flat sides.
    objects = load_object_library()
    scene = build_scene(load_scene_spec(find_scene("pick_place_bottle_cup"), objects), 1,
                        objects)
    keypoints = {"grasp_left": {"role": "held", "description": "a point on the left side of "
                                "the white mug's handle, seen from the robot"},
                 "grasp_right": {"role": "held", "description": "the point on the right side "
                                 "of the white mug's handle, opposite grasp_left"}}
    cloud = sample_cloud(scene, scene.instance("white_mug"))
    left, right = KeypointResolver().resolve(keypoints, {"held": cloud},
                                             {"held": ["white mug"]},
                                             normal_constraint=NormalConstraint("upright", 20.0))
    assert left.evidence.steps[2] == ("with room for a finger from above", 222)
    handle = part_cloud(scene, scene.instance("white_mug"), "handle").points.mean(axis=0)
    radial = (handle - cloud.points.mean(axis=0))[:2]
    radial /= np.linalg.norm(radial)
    assert left.keypoint.normal is not None and right.keypoint.normal is not None
    # Both normals across the radial plane of the handle, facing away from each other.
    assert abs(float(left.keypoint.normal[:2] @ radial)) < 0.05
    assert float(left.keypoint.normal @ right.keypoint.normal) == pytest.approx(-1.0, abs=0.01)
    assert float(np.linalg.norm(left.keypoint.position - right.keypoint.position)) == \
        pytest.approx(0.0127, abs=0.001)


def test_a_rim_pinch_closes_straight_across_the_wall(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path) -> None:
    # The pour's grasp: the cup's far rim and the inner face opposite it. The inner point
    # nearest in space may lie a sample aside; across the 4 mm wall that would turn the
    # closing axis by tens of degrees, and the pads would meet the wall edge-on.
    request = request_for_step(library, "Grasp", "bead cup", meta="Pour")
    contract = fill(request, library, OfflineAgent(), artifacts).document["spec"]["contract"]
    outer, inner = (r.keypoint for r in _resolve(scenes["functional_pour"], "bead_cup", contract))
    assert outer.normal is not None
    closing = (inner.position - outer.position) / np.linalg.norm(inner.position - outer.position)
    assert float(np.degrees(np.arccos(-closing @ outer.normal))) < 10.0
    assert 0.002 < float(np.linalg.norm(inner.position - outer.position)) < 0.006


def test_a_rim_pinch_moves_round_the_rim_away_from_a_brick_inside(
        scenes: dict[str, BuiltScene], library: SkillLibrary, artifacts: Path) -> None:
    # Task C's pour: the cup's rim farthest from the robot had a brick leaning against its
    # inside, and the inner finger came down onto it. A 25 mm brick 10 mm under the rim,
    # against the wall where the pinch went without it, sends the pinch round the rim.
    request = request_for_step(library, "Grasp", "bead cup", meta="Pour")
    contract = fill(request, library, OfflineAgent(), artifacts).document["spec"]["contract"]
    cloud = sample_cloud(scenes["functional_pour"], scenes["functional_pour"].instance("bead_cup"))
    names = {"held": ["bead cup"]}
    alone = KeypointResolver().resolve(contract["keypoints"], {"held": cloud}, names)
    outer = alone[0].keypoint
    assert outer.normal is not None
    inward = -np.array([*outer.normal[:2], 0.0]) / np.linalg.norm(outer.normal[:2])
    centre = outer.position + 0.018 * inward - np.array([0.0, 0.0, 0.0225])
    grid = np.stack(np.meshgrid(*[np.linspace(-0.0125, 0.0125, 6)] * 3), -1).reshape(-1, 3)
    brick = centre + grid
    around = {"bead_cup": cloud.points, "brick": brick}
    moved = KeypointResolver().resolve(contract["keypoints"], {"held": cloud}, names,
                                       surroundings=around)
    left, right = (r.keypoint for r in moved)
    assert float(np.linalg.norm(left.position - outer.position)) > 0.02
    for contact in (left, right):
        assert float(np.linalg.norm(brick[:, :2] - contact.position[:2], axis=1).min()) > 0.016
    assert ("clear of the objects around" in [why for why, _ in moved[0].evidence.steps])
    assert 0.002 < float(np.linalg.norm(right.position - left.position)) < 0.006
