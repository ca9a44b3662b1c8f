"""What a grounder is shown of the contract: all of it, or under ablation A1 the keypoint
labels (with their roles) and so their number, nothing else; the oracle grounder places the
green bottle's side grasp from the contract, and without it the labels' defaults (the top)."""

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.free_floor import MARGIN_M, container_floor, footprint_of
from maniskill.perception.grounder import GroundingFailed, GroundingRequest
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.plan.program import AtomicStep
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec
from tests.perception.test_free_floor import _box, _cloud, _grid
from tests.sim.goal_helpers import DROP, long_side_slot, pack, place_at, place_in

SCENE = Path(__file__).parents[1] / "execute" / "scenes" / "run_bottle_box.yaml"
STEP = AtomicStep("Grasp", "green bottle", None, (), 0, "Pick", 0, None, ("MoveTo",))


@pytest.fixture(scope="module")
def artifact(library: SkillLibrary, artifacts: Path) -> dict[str, Any]:
    request = request_for_step(library, "Grasp", "green bottle", meta="Pick", index=0)
    document = fill(request, library, OfflineAgent(), artifacts).document
    assert document["spec"]["contract"]["normal"]["constraint"] == "upright"
    return document


def _request(artifact: dict[str, Any], withhold: bool) -> GroundingRequest:
    return GroundingRequest(0, STEP, artifact, "green_bottle", None, withhold_contract=withhold)


def test_a1_shows_only_the_labels_and_their_roles(artifact: dict[str, Any]) -> None:
    assert _request(artifact, False).contract_shown() == artifact["spec"]["contract"]
    assert _request(artifact, True).contract_shown() == {
        "keypoints": {"grasp_left": {"role": "held"}, "grasp_right": {"role": "held"}},
        "normal": {"constraint": "none"}}


def test_the_oracle_places_a_cap_grasp_from_the_contract_and_without_it_one_on_the_top(
        artifact: dict[str, Any]) -> None:
    objects = load_object_library()
    scene = build_scene(load_scene_spec(SCENE, objects), 0, objects)
    grounder = OracleGrounder(scene, 0.75)
    cap = grounder.ground(_request(artifact, False), None, object())
    above = grounder.ground(_request(artifact, True), None, object())
    bottle = cap.step.held
    assert bottle is not None
    top = float(bottle.points[:, 2].max())
    left, right = (cap.step.keypoint(k) for k in ("grasp_left", "grasp_right"))
    for keypoint in (left, right):
        assert keypoint.normal is not None and abs(float(keypoint.normal[2])) < 1e-9
        # On the cap: its upper fifth (the 12 mm cap of the 108 mm bottle, the neck's top).
        assert top - 0.2 * bottle.dimensions["height"] <= keypoint.position[2] <= top
    # Across the cap, 25.3 mm (its radius 12.65 mm), left to right as the robot sees it.
    assert float(np.linalg.norm(left.position - right.position)) == pytest.approx(0.0253,
                                                                                  abs=0.001)
    assert left.position[1] > right.position[1]
    for keypoint in ("grasp_left", "grasp_right"):
        # Without the contract, the label's default: the top, facing up.
        assert np.allclose(above.step.keypoint(keypoint).normal, [0.0, 0.0, 1.0])
    assert cap.notes == (
        "grasp_left: the cap (234) -> the side (141) -> with room for a finger from above "
        "(141) -> clear of the objects around (141) -> the side facing left (18) -> where its "
        "side is upright (18)",
        "grasp_right: the cap (234) -> the side (141) -> with room for a finger from above "
        "(141) -> clear of the objects around (141) -> facing the other way (46) -> across "
        "from the reference (1) -> the farthest across (1)")
    assert all("warning: description withheld" in note for note in above.notes)


PLACE = AtomicStep("MoveTo", "black pen", "brown box", (), 3, "Place", 0, "above", ("Release",))


def test_the_pen_goes_on_the_free_floor_of_a_box_three_objects_already_lie_in(
        library: SkillLibrary, artifacts: Path) -> None:
    """Long-horizon six objects, the lego, the cup and the penguin set in the box by hand and
    settled, the pen turned on the table to lie along the box's long side (the free floor
    keeps the held object's turn; a pen lying across the box may find no spot): the pen's
    target point lies over the box's free floor, its footprint clear of them, not on the
    box's centre."""
    request = request_for_step(library, "MoveTo", "black pen", target="brown box",
                               meta="Place", index=0, mode="above")
    document = fill(request, library, OfflineAgent(), artifacts).document
    assert document["spec"]["contract"]["keypoints"]["target_point"]["description"] == \
        "the centre of the brown box's opening"
    scene = build_scene(load_scene_spec(find_scene("long_horizon_six_objects")), seed=0)
    scene.settle(0.3)
    inside = ("red_lego", "black_cup", "penguin")
    for slot in pack(scene, inside, "brown_box"):
        place_in(scene, slot, "brown_box")
    pen_at = scene.data.xpos[scene.model.body("black_pen").id].copy()
    box_turn = scene.data.xmat[scene.model.body("brown_box").id].reshape(3, 3)
    place_at(scene, "black_pen", np.array([*pen_at[:2], 0.75 + DROP]),
             box_turn @ Rotation.from_euler("z", long_side_slot(scene, "black_pen",
                                                                "brown_box").yaw).as_matrix())
    scene.settle(1.0)
    grounder = OracleGrounder(scene, 0.75)
    grounding = grounder.ground(GroundingRequest(3, PLACE, document, "black_pen", "brown_box"),
                                None, object())
    point = grounding.step.keypoint("target_point")
    assert point is not None and point.normal is not None
    assert np.allclose(point.normal, [0.0, 0.0, 1.0])
    clouds = grounder.clouds()
    floor = container_floor(clouds["brown_box"])
    assert floor is not None
    # Over the hollow, at the opening's height.
    assert bool(floor.over(np.array([[*point.position[:2], floor.rim_z]]))[0])
    assert point.position[2] == pytest.approx(floor.rim_z)
    # The pen's footprint there keeps the margin from every object in the box.
    pen = footprint_of("black_pen", clouds["black_pen"].points)
    for ident in inside:
        offsets = clouds[ident].points[:, :2] - point.position[:2]
        assert float(pen.distance(offsets).min()) >= MARGIN_M - floor.cell, ident
    # Not the centre of the box's opening, where the resolver alone puts it.
    assert float(np.linalg.norm(point.position[:2] - floor.centre)) > 0.03
    note = grounding.notes[-1]
    assert note.startswith("target_point: free floor: 3 objects already in 'brown_box' "
                           "(black_cup, penguin, red_lego); spot (")
    assert note.endswith(" mm clearance")


def test_a_brick_with_no_free_floor_left_in_the_cup_goes_onto_the_one_there(
        library: SkillLibrary, artifacts: Path) -> None:
    """Task C's cup: the yellow brick set in it by hand; the blue one has no spot of its own on
    the 8 cm floor, so it is let go over the cup's centre, onto the yellow one, and said."""
    request = request_for_step(library, "MoveTo", "blue lego", target="black cup",
                               meta="Place", index=0, mode="above")
    document = fill(request, library, OfflineAgent(), artifacts).document
    scene = build_scene(load_scene_spec(find_scene("long_horizon_task_c")), seed=0)
    scene.settle(0.3)
    for slot in pack(scene, ("yellow_lego",), "black_cup"):
        place_in(scene, slot, "black_cup")
    scene.settle(1.0)
    place = AtomicStep("MoveTo", "blue lego", "black cup", (), 1, "Place", 0, "above",
                       ("Release",))
    grounder = OracleGrounder(scene, 0.75)
    grounding = grounder.ground(GroundingRequest(3, place, document, "blue_lego", "black_cup"),
                                None, object())
    note = grounding.notes[-1]
    assert note.startswith("target_point: warning: no free floor left in 'black_cup' for the ")
    assert note.endswith("; let go over the opening's centre")
    floor = container_floor(grounder.clouds()["black_cup"])
    point = grounding.step.keypoint("target_point")
    assert floor is not None and point is not None
    assert float(np.linalg.norm(point.position[:2] - floor.centre)) < 0.005


class _SeenGrounder(OracleGrounder):
    """The oracle's logic on clouds a test gives it."""

    def __init__(self, seen: dict[str, ColouredCloud]) -> None:
        super().__init__(None, 0.0)  # type: ignore[arg-type]  # no scene: `clouds` is given
        self.seen = seen

    def clouds(self) -> dict[str, ColouredCloud]:
        return self.seen


def test_an_object_wider_than_the_box_across_is_refused_with_both_widths(
        library: SkillLibrary, artifacts: Path) -> None:
    request = request_for_step(library, "MoveTo", "blue lego", target="brown box",
                               meta="Place", index=0, mode="above")
    document = fill(request, library, OfflineAgent(), artifacts).document
    # A 24 x 20 cm open box and, held over it, a 30 x 26 cm plank.
    plank = _grid(0.35, 0.65, -0.13, 0.13, 0.15)
    seen = {"brown_box": _box(), "blue_lego": _cloud("blue_lego", plank)}
    place = AtomicStep("MoveTo", "blue lego", "brown box", (), 1, "Place", 0, "above",
                       ("Release",))
    with pytest.raises(GroundingFailed) as caught:
        _SeenGrounder(seen).ground(GroundingRequest(1, place, document, "blue_lego",
                                                    "brown_box"), None, object())
    assert str(caught.value) == (
        "step 1: cannot ground keypoint target_point: 'blue_lego' is 260 mm across its "
        "narrow side, wider than the 185 mm of 'brown_box''s floor")
