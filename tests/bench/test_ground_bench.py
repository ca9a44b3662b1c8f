"""`bench/ground_bench` and `bench/ground_reference`: the reference keypoints sit where the
object library's part geometry puts them, a displaced keypoint gives its displacement as
the error, and every shipped keypoint has a reference entry (the resolver's own figures
are measured by `msf bench ground`, never asserted)."""

from functools import cache
from pathlib import Path

import numpy as np
import pytest

from maniskill.bench.ground_bench import _compare, _Pair, _Tally, artifact_uses
from maniskill.bench.ground_reference import (
    ReferenceUndefined,
    find_rule,
    load_reference_rules,
    reference_point,
)
from maniskill.cli.library_sources import load_skill_library
from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.perception.keypoint_records import KeypointEvidence, ResolvedKeypoint
from maniskill.plan.program import AtomicStep
from maniskill.resources import data_dir
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

FILLED = data_dir("skills") / "filled"


@cache
def _objects() -> ObjectLibrary:
    return load_object_library()


@cache
def _scene(name: str) -> BuiltScene:
    return build_scene(load_scene_spec(find_scene(name), _objects()), 0, _objects())


def _grasp(held: str) -> AtomicStep:
    return AtomicStep("Grasp", held, None, (), 0, "Pick", 0, None, ("MoveTo", "Release"))


def _resolved(label: str, position: np.ndarray, normal: np.ndarray) -> ResolvedKeypoint:
    return ResolvedKeypoint(GroundedKeypoint(label, position, normal),
                            KeypointEvidence(label, (), ()))


def test_screwdriver_handle_sides_are_across_the_handle_at_its_centre() -> None:
    scene = _scene("pick_place_tool")
    instance = scene.instance("red_screwdriver")
    handle = scene.model.geom("red_screwdriver/handle").id
    centre = scene.data.geom_xpos[handle]
    axis = scene.data.geom_xmat[handle].reshape(3, 3)[:, 2]
    spec = _objects().get("red_screwdriver")
    rules = load_reference_rules()
    left_rule = find_rule(rules, "red_screwdriver", "grasp_left", "the left side of the handle")
    right_rule = find_rule(rules, "red_screwdriver", "grasp_right", "opposite grasp_left")
    assert left_rule is not None and right_rule is not None
    left = reference_point(scene, instance, spec, left_rule)
    right = reference_point(scene, instance, spec, right_rule, done={"grasp_left": left})
    for point, sign in ((left, 1.0), (right, -1.0)):
        offset = point.position - centre
        assert abs(offset @ axis) < 1e-9  # at the handle's centre along its length
        assert np.linalg.norm(offset) == pytest.approx(0.013)  # on its 13 mm radius
        assert abs(point.normal @ axis) < 1e-9 and abs(point.normal[2]) < 1e-9
        assert sign * point.normal[1] > 0  # the left one faces the robot's left
    assert np.allclose(left.normal, -right.normal)


def test_the_box_opening_is_on_its_axis_at_its_top() -> None:
    scene = _scene("pick_place_tool")
    rule = find_rule(load_reference_rules(), "brown_box", "target_point",
                     "the centre of the brown box's opening")
    assert rule is not None
    point = reference_point(scene, scene.instance("brown_box"), _objects().get("brown_box"),
                            rule)
    body = scene.data.xpos[scene.model.body("brown_box").id]
    # The table's top at 0.75 m, the 2 mm drop, the 7 cm box.
    assert np.allclose(point.position, [body[0], body[1], 0.75 + 0.002 + 0.07])
    assert np.allclose(point.normal, [0.0, 0.0, 1.0])


def test_a_square_brick_has_no_long_side_faces() -> None:
    scene = _scene("pick_place_lego")
    rule = find_rule(load_reference_rules(), "yellow_lego", "grasp_left", "long side faces")
    assert rule is not None
    with pytest.raises(ReferenceUndefined, match=r"^a square part has no long side faces$"):
        reference_point(scene, scene.instance("yellow_lego"), _objects().get("yellow_lego"),
                        rule)


def test_a_cloth_has_no_reference() -> None:
    rule = find_rule(load_reference_rules(), "blue_towel", "grasp_left", "its edge")
    assert rule is not None and rule.rule == "none"


def _pair(scene: str, artifact: str, held: str) -> tuple[_Pair, dict[str, object]]:
    pair = _Pair(_scene(scene), 0, _objects(), FILLED / "Grasp" / artifact, _grasp(held))
    tally = _Tally()
    references = pair.references(tally)
    assert not tally.undefined
    return pair, references  # type: ignore[return-value]


def test_a_displaced_keypoint_gives_its_displacement_as_the_error() -> None:
    pair, references = _pair("pick_place_lego", "red-lego--4f1ab33f1eb8.yaml", "red lego")
    left, right = (references[k][0] for k in ("grasp_left", "grasp_right"))  # type: ignore[index]
    # The red lego's long side faces: either may be grasp_left, so swapped sides count as
    # the better order, and 3 mm along z is a 3 mm error.
    shift = np.array([0.0, 0.0, 0.003])
    cases = _compare(pair, [_resolved("grasp_left", right.position + shift, right.normal),
                            _resolved("grasp_right", left.position, left.normal)],
                     references)  # type: ignore[arg-type]
    assert [(c.label, c.error_mm, round(c.normal_deg or 0.0, 6)) for c in cases] == [
        ("grasp_left", 3.0, 0.0), ("grasp_right", 0.0, 0.0)]
    assert np.linalg.norm(left.position - right.position) == pytest.approx(0.032 - 0.0004)


def test_sides_named_by_the_description_are_never_swapped() -> None:
    pair, references = _pair("pick_place_tool", "red-screwdriver--e3bd20379782.yaml",
                             "red screwdriver")
    left, right = (references[k][0] for k in ("grasp_left", "grasp_right"))  # type: ignore[index]
    cases = _compare(pair, [_resolved("grasp_left", right.position, right.normal),
                            _resolved("grasp_right", left.position, left.normal)],
                     references)  # type: ignore[arg-type]
    assert [(c.error_mm, round(c.normal_deg or 0.0, 6)) for c in cases] == [(26.0, 180.0)] * 2


def test_every_shipped_keypoint_has_a_reference_entry() -> None:
    from maniskill.artifacts.yaml_io import read_yaml
    from maniskill.execute.object_names import SceneObjects

    rules, missing = load_reference_rules(), []
    uses = artifact_uses(load_skill_library(None).library)
    for path in sorted(Path(FILLED).rglob("*.yaml")):
        key = f"{path.parent.name}/{path.name}"
        assert key in uses, f"{key} is the contract of no suite step"
        keypoints = read_yaml(path)["spec"]["contract"]["keypoints"]
        for scene_name, step in uses[key]:
            spec = load_scene_spec(find_scene(scene_name), _objects())
            names = SceneObjects(scene_name, {p.id: _objects().get(p.object)
                                              for p in spec.objects})
            ids = {p.id: p.object for p in spec.objects}
            for label, entry in keypoints.items():
                name = step.held if entry["role"] == "held" else step.target
                if name is None:
                    continue  # a lift's target point: no object
                obj = ids[names.resolve(name)]
                if find_rule(rules, obj, label, entry.get("description", "")) is None:
                    missing.append(f"{obj} {label}: {entry.get('description')}")
    assert missing == []
