"""Template instantiation: stages of the filled templates become Cartesian waypoints."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from maniskill.compile.finger_clearance import FingerClearance
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.offsets import offset_range
from maniskill.compile.palm_clearance import PalmClearance
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.compile.template_instantiation import (
    CARRY_YAW_DEG,
    FINGER_OVER_M,
    GRIPPER_DWELL_S,
    LEAN_BACK_DEG,
    PRESS_FLOOR_M,
    GroundingInvalid,
    TemplateInstantiator,
)
from maniskill.exceptions import CompileError
from maniskill.fill.filler import request_for_step
from maniskill.library import SkillLibrary
from maniskill.robot.geometry_spec import FingerPadSpec
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import (
    cylinder,
    grounded,
    open_box,
    side_contacts,
    side_grasp_request,
)

DOWN = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # tool x pointing down
START = Pose("tcp", "base_link", [0.35, 0.2, 0.95], DOWN)


@pytest.fixture(scope="module")
def instantiator(library: SkillLibrary) -> TemplateInstantiator:
    return TemplateInstantiator(library)


def cup() -> ObjectGeometry:
    return cylinder("black cup", 0.45, 0.15, 0.045, 0.09)


def test_side_grasp_of_a_carton(library: SkillLibrary, instantiator: TemplateInstantiator
                               ) -> None:
    # A carton the offline agent takes from the side (horizontal normals).
    request = side_grasp_request(library, "juice carton")
    step = grounded(library, request, side_contacts(cup(), 0.045), cup())
    plan = instantiator.instantiate(step, "left", START, np.random.default_rng(0))
    assert [w.stage for w in plan.waypoints] == [
        "pre_grasp2",
        "pre_grasp1",
        "grasp",
        "post_grasp",
        "retract",
    ]
    assert [w.motion for w in plan.waypoints] == ["free", "linear", "linear", "linear", "linear"]
    grasp = plan.waypoints[2]
    np.testing.assert_allclose(grasp.pose.position, [0.45, 0.15, 0.795], atol=1e-9)
    approach = grasp.pose.rotation[:, 0]
    # Horizontal, away from the robot, perpendicular to the contacts' line (along y here).
    np.testing.assert_allclose(approach, [1.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(abs(grasp.pose.rotation[:, 1]), [0.0, 1.0, 0.0], atol=1e-9)
    assert (grasp.gripper, grasp.gripper_opening_m, grasp.dwell_s) == (
        "close",
        0.0,
        GRIPPER_DWELL_S,
    )
    first = plan.waypoints[0]
    assert (first.gripper, first.gripper_opening_m) == ("open", 0.1)  # 9 cm + margin, capped
    # pre_grasp2 stands off along the approach by the sampled offset of its class.
    standoff = float(np.dot(grasp.pose.position - first.pose.position, approach))
    filled = step.artifact["spec"]["template"]["stages"]["pre_grasp2"]
    span = offset_range(library.offset_classes[filled["offset"]], 0.09, "held.height")
    assert span.low_m <= standoff <= span.high_m
    np.testing.assert_allclose(
        np.cross(grasp.pose.position - first.pose.position, approach), 0.0, atol=1e-9
    )
    tolerance = library.tolerance_classes["precise"]
    assert tolerance.position_m[0] <= grasp.position_tolerance_m <= tolerance.position_m[1]
    lift = plan.waypoints[3].pose.position - grasp.pose.position
    assert lift[0] == pytest.approx(0.0) and lift[1] == pytest.approx(0.0) and lift[2] > 0.0


def test_top_down_grasp_without_context(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Grasp", "black cup", meta="Pour", ablation="a2")
    geometry = cup()
    rim = [
        GroundedKeypoint("grasp_left", [0.45, 0.195, 0.84]),
        GroundedKeypoint("grasp_right", [0.45, 0.105, 0.84]),
    ]
    plan = instantiator.instantiate(
        grounded(library, request, rim, geometry), "left", START, np.random.default_rng(0)
    )
    grasp = plan.waypoints[2].pose
    np.testing.assert_allclose(grasp.rotation[:, 0], [0.0, 0.0, -1.0], atol=1e-9)
    # pre-grasp stand-offs are straight above the grasp.
    np.testing.assert_allclose(plan.waypoints[1].pose.position[:2], grasp.position[:2], atol=1e-9)


def _lying_cable(direction_deg: float) -> ObjectGeometry:
    """Points of a 7 mm cable 20 cm long lying on the table at (0.40, 0.20), along
    `direction_deg` in plan."""
    along = np.array([np.cos(np.radians(direction_deg)), np.sin(np.radians(direction_deg))])
    side = np.array([-along[1], along[0]])
    points = [[*(np.array([0.40, 0.20]) + t * along + 0.0035 * np.cos(a) * side),
               0.7535 + 0.0035 * np.sin(a)]
              for t in np.linspace(-0.10, 0.10, 81) for a in np.linspace(0, 2 * np.pi, 12)]
    dims = {"height": 0.007, "length": 0.20, "width": 0.007, "depth": 0.007,
            "diameter": 0.20}
    return ObjectGeometry("black usb cable", np.array(points), dims)


def test_a_grasp_from_above_closes_square_to_what_lies_long_under_it(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    # The contacts' line 16 deg off square to the cable (as the resolver gave it on the
    # suite's cable): the grasp closes square to it, about the same midpoint.
    cable = _lying_cable(30.0)
    off = np.radians(30.0 + 90.0 + 16.0)
    half = 0.0035 * np.array([np.cos(off), np.sin(off), 0.0])
    middle = np.array([0.40, 0.20, 0.7535])
    contacts = [GroundedKeypoint("grasp_left", middle - half),
                GroundedKeypoint("grasp_right", middle + half)]
    request = request_for_step(library, "Grasp", "black usb cable", meta="Pick")
    plan = instantiator.instantiate(grounded(library, request, contacts, cable), "left", START,
                                    np.random.default_rng(0))
    grasp = plan.waypoints[2].pose
    closing = grasp.rotation[:, 1]
    along = np.array([np.cos(np.radians(30.0)), np.sin(np.radians(30.0)), 0.0])
    assert abs(float(closing @ along)) < 1e-6
    np.testing.assert_allclose(grasp.position[:2], middle[:2], atol=1e-9)
    # A brick (as wide as long under the pads) keeps its contacts' line.
    brick = cylinder("red lego", 0.40, 0.20, 0.016, 0.02)
    plan = instantiator.instantiate(grounded(library, request, contacts, brick), "left", START,
                                    np.random.default_rng(0))
    kept = plan.waypoints[2].pose.rotation[:, 1]
    assert abs(float(kept @ (half / np.linalg.norm(half)))) > 1.0 - 1e-9


def test_the_same_seed_gives_the_same_waypoints(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    step = grounded(library, request, side_contacts(cup(), 0.045), cup())
    a, b, c = (
        instantiator.instantiate(step, "left", START, np.random.default_rng(s)) for s in (7, 7, 8)
    )
    positions = [[w.pose.position for w in p.waypoints] for p in (a, b, c)]
    np.testing.assert_array_equal(positions[0], positions[1])
    assert not np.allclose(positions[0][0], positions[2][0])


def test_place_carries_the_object_over_the_target_and_lets_go(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("brown box", 0.40, -0.20, 0.08, 0.10)
    lego = cylinder("red lego", 0.45, 0.10, 0.02, 0.04, table=0.80)  # held, lifted
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.83], DOWN)
    move = request_for_step(library, "MoveTo", "red lego", meta="Place", target="brown box")
    kp = GroundedKeypoint("target_point", [0.40, -0.20, 0.80])
    plan = instantiator.instantiate(
        grounded(library, move, [kp], lego, box), "left", holding, np.random.default_rng(1)
    )
    assert [w.stage for w in plan.waypoints] == ["transit", "settle"]
    assert [w.motion for w in plan.waypoints] == ["free", "linear"]
    transit, settle = (w.pose.position for w in plan.waypoints)
    np.testing.assert_allclose(transit[:2], [0.40, -0.20])
    # The lego reaches 3 cm below the tool; its lowest point clears the box top (0.85).
    assert settle[2] - 0.03 > 0.85 and transit[2] > settle[2]
    release = request_for_step(library, "Release", "red lego", meta="Place")
    over = plan.waypoints[-1].pose
    let_go = instantiator.instantiate(
        grounded(library, release, [], lego), "left", over, np.random.default_rng(1)
    )
    opened, withdrawn = let_go.waypoints
    assert (opened.gripper, opened.gripper_opening_m) == ("open", 0.1)  # opening not known
    np.testing.assert_allclose(opened.pose.position, over.position)
    assert withdrawn.pose.position[2] > over.position[2]  # back out along the approach: up
    assert all(w.least_pose is None for w in plan.waypoints)  # only a withdraw ends early


def test_a_release_opens_as_far_past_what_it_holds_as_a_grasp_opens_past_its_contacts(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    lego = cylinder("red lego", 0.40, -0.20, 0.016, 0.03, table=0.86)
    release = grounded(library, request_for_step(library, "Release", "red lego", meta="Place"),
                       [], lego)
    over = Pose("tcp", "base_link", [0.40, -0.20, 0.90], DOWN)

    def opening(closed_on: float) -> float | None:
        plan = instantiator.instantiate(release, "left", over, np.random.default_rng(1),
                                        opening_m=closed_on)
        return plan.waypoints[0].gripper_opening_m

    # The fingers closed on the 32 mm brick open 20 mm wider, not the whole 100 mm stroke
    # (a tilted hand's outer finger swung into the wall of the box it let go in).
    assert opening(0.031) == pytest.approx(0.051)
    assert opening(0.095) == pytest.approx(0.1)  # never past the stroke


def test_a_withdraw_may_end_once_the_fingers_are_off_what_they_let_go(
    library: SkillLibrary,
) -> None:
    fingers = FingerClearance(FingerPadSpec(0.01, 0.05, 0.008, 0.02, 1.2))
    instantiator = TemplateInstantiator(library, fingers=fingers)
    over = Pose("tcp", "base_link", [0.40, -0.20, 0.95], DOWN)
    # A cup held over the box by its top, the tool 1 cm under its rim.
    held = cylinder("black cup", 0.40, -0.20, 0.045, 0.09, table=0.87)
    release = request_for_step(library, "Release", "black cup", meta="Place")
    opened, withdrawn = instantiator.instantiate(
        grounded(library, release, [], held), "left", over, np.random.default_rng(1)
    ).waypoints
    assert opened.least_pose is None and withdrawn.least_pose is not None
    # The fingers' corners, 20 mm below the tool, FINGER_OVER_M over where it let go (lower
    # than the cup's rim); the offset goes on beyond.
    np.testing.assert_allclose(withdrawn.least_pose.position,
                               [0.40, -0.20, 0.95 + 0.020 + FINGER_OVER_M], atol=1e-9)
    assert withdrawn.pose.position[2] > withdrawn.least_pose.position[2]


def _with_hand(library: SkillLibrary, model: RobotModel) -> TemplateInstantiator:
    """An instantiator that knows the R1-Lite's pads and the left palm's keep."""
    fingers = FingerClearance(FingerPadSpec(0.01, 0.05, 0.008, 0.02, 1.2))
    return TemplateInstantiator(library, fingers=fingers,
                                palm=PalmClearance.of(model, "left", SceneCheckOptions()))


def test_fingers_holding_a_flat_object_pass_over_the_target_with_the_checks_clearance(
    library: SkillLibrary, model: RobotModel,
) -> None:
    instantiator = _with_hand(library, model)
    box = cylinder("brown box", 0.40, -0.20, 0.08, 0.10)  # top at 0.85
    # A 9 mm pen held by the fingertips, lifted: it reaches 22 mm below the tool, the
    # closed fingers 20 mm.
    pen = cylinder("black pen", 0.45, 0.10, 0.0045, 0.009, table=0.808)
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.830], DOWN)
    move = request_for_step(library, "MoveTo", "black pen", meta="Place", target="brown box")
    kp = GroundedKeypoint("target_point", [0.40, -0.20, 0.85])
    plan = instantiator.instantiate(
        grounded(library, move, [kp], pen, box), "left", holding, np.random.default_rng(1)
    )
    settle = plan.waypoints[-1].pose.position
    # The pen's own rule (its lowest point the offset over the top) leaves the fingertips
    # 2 mm higher than the pen, within the check's margin; they go the clearance higher.
    assert settle[2] - 0.020 == pytest.approx(0.85 + 0.010 + FINGER_OVER_M)


def test_a_carry_passes_over_what_already_stands_in_the_box_by_the_checks_clearance(
    library: SkillLibrary, model: RobotModel,
) -> None:
    instantiator = _with_hand(library, model)
    box = cylinder("brown box", 0.40, -0.20, 0.12, 0.07)  # top at 0.82
    # An 11 cm toy in the box, 4 cm from the place point: 4 cm taller than the walls.
    toy = cylinder("penguin", 0.40, -0.16, 0.03, 0.11)
    far_toy = cylinder("penguin", 0.40, 0.30, 0.03, 0.11)  # elsewhere on the table
    lego = cylinder("red lego", 0.45, 0.10, 0.02, 0.04, table=0.80)  # held, lifted
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.83], DOWN)
    move = request_for_step(library, "MoveTo", "red lego", meta="Place", target="brown box")
    kp = GroundedKeypoint("target_point", [0.40, -0.20, 0.77])

    def settle(obstacle: ObjectGeometry) -> float:
        step = replace(grounded(library, move, [kp], lego, box), obstacles=(obstacle,))
        plan = instantiator.instantiate(step, "left", holding, np.random.default_rng(1))
        return float(plan.waypoints[-1].pose.position[2])

    # The lego's lowest point (3 cm under the tool) over the toy's top (0.86) by the keep
    # and FINGER_OVER_M at least; a toy out of reach of the place point changes nothing.
    assert instantiator.palm is not None
    assert settle(toy) - 0.03 >= 0.86 + instantiator.palm.keep_m + FINGER_OVER_M - 1e-9
    assert settle(far_toy) - 0.03 < 0.86


def test_put_down_lowers_the_held_object_straight_down_to_just_over_the_table(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    lego = cylinder("red lego", 0.45, 0.10, 0.02, 0.04, table=0.80)  # lifted 5 cm
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.83], DOWN)
    down = request_for_step(library, "MoveTo", "red lego", meta="PutDown")
    step = grounded(library, down, [], lego)
    plan = instantiator.instantiate(step, "left", holding, np.random.default_rng(1))
    assert down.mode == "down"
    assert [(w.stage, w.motion) for w in plan.waypoints] == [("set_down", "linear")]
    lowered = plan.waypoints[0].pose
    np.testing.assert_allclose(lowered.position[:2], [0.45, 0.10])  # where it was lifted
    np.testing.assert_allclose(lowered.rotation, DOWN)
    # The lego reaches 3 cm below the tool: its lowest point the close offset over the table.
    filled = step.artifact["spec"]["template"]["stages"]["set_down"]
    span = offset_range(library.offset_classes[filled["offset"]], 0.04, "held.height")
    clearance = lowered.position[2] - 0.03 - step.table_height
    assert filled["offset"] == "close" and span.low_m <= clearance <= span.high_m


def test_pouring_tilt_is_an_arc_about_the_lip(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    geometry = cylinder("cup", 0.45, 0.10, 0.04, 0.09, table=0.95)
    box = cylinder("box", 0.45, -0.15, 0.08, 0.10)
    held_at = Pose("tcp", "base_link", [0.45, 0.10, 0.99], DOWN)
    request = request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    lip = GroundedKeypoint("pivot", [0.45, 0.06, 1.04])
    plan = instantiator.instantiate(
        grounded(library, request, [lip], geometry, box), "left", held_at, np.random.default_rng(0)
    )
    stages = [w.stage for w in plan.waypoints]
    assert stages == ["tilt"] * 8 + ["pour_hold"] + ["untilt"] * 8
    radius = np.linalg.norm(held_at.position - lip.position)
    for w in plan.waypoints[:8]:
        assert np.linalg.norm(w.pose.position - lip.position) == pytest.approx(radius)
    tilted = plan.waypoints[7].pose
    assert tilted.distance_to(held_at)[1] == pytest.approx(np.radians(110.0))
    np.testing.assert_allclose(plan.waypoints[-1].pose.position, held_at.position, atol=1e-9)


#: The R1-Lite's fingertips frame in the tool frame: 20 mm on along the approach.
FINGERTIPS = {"fingertips": np.array([0.02, 0.0, 0.0])}


def test_press_puts_the_fingertips_past_the_surface_by_the_depth(
    library: SkillLibrary
) -> None:
    # press.skill's pre_press and press place the fingertips, so the tool centre stays
    # 20 mm behind them: above the button as they close, and above its top as they press.
    instantiator = TemplateInstantiator(library, contact_points=FINGERTIPS)
    button = cylinder("push button", 0.45, 0.0, 0.02, 0.03)
    request = request_for_step(library, "Press", "push button")
    top = GroundedKeypoint("press_point", [0.45, 0.0, 0.78], [0.0, 0.0, 1.0])
    step = grounded(library, request, [top], None, button)
    plan = instantiator.instantiate(step, "right", START, np.random.default_rng(0))
    pre, press, back = plan.waypoints
    offset = offset_range(library.offset_classes["close"], 0.03, "target.height")
    assert pre.gripper == "close"
    assert 0.78 + 0.02 + offset.low_m <= pre.pose.position[2] <= 0.78 + 0.02 + offset.high_m
    depth = step.artifact["spec"]["template"]["stages"]["press"]["params"]["depth"]["value"]
    np.testing.assert_allclose(press.pose.position, [0.45, 0.0, 0.78 - depth + 0.02],
                               atol=1e-9)
    assert back.pose.position[2] > press.pose.position[2]


def test_a_press_on_a_cloth_squeezes_it_onto_the_table_in_a_touch_stage(
    library: SkillLibrary
) -> None:
    # The towel's top is 3 mm over the table: a large object's 12 mm press would put the
    # fingertips 9 mm into the table. They stop 3 mm over it, squeezing the 6 mm cloth to
    # half its thickness, and the press may come that near.
    instantiator = TemplateInstantiator(library, contact_points=FINGERTIPS)
    towel = cylinder("towel", 0.42, 0.0, 0.1, 0.003)
    request = request_for_step(library, "Press", "towel", meta="Fold", mode="pin")
    top = GroundedKeypoint("press_point", [0.42, 0.0, 0.753], [0.0, 0.0, 1.0])
    step = grounded(library, request, [top], None, towel)
    plan = instantiator.instantiate(step, "left", START, np.random.default_rng(0))
    assert [w.stage for w in plan.waypoints] == ["pre_press", "press"]
    depth = step.artifact["spec"]["template"]["stages"]["press"]["params"]["depth"]["value"]
    assert depth == pytest.approx(0.012)
    np.testing.assert_allclose(plan.waypoints[-1].pose.position,
                               [0.42, 0.0, 0.75 + PRESS_FLOOR_M + 0.02], atol=1e-9)
    assert plan.touch_stages == frozenset({"press"})


def test_a_fold_lays_the_edge_over_the_anchor_not_over_the_lifted_flap(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    # The towel as the fold sees it: flat on the table, its right flap lifted 7 cm into the
    # hand at the tool. Held and target are the same cloth: its top and its hang are the
    # flap, so the fold's heights are over the anchor on the cloth, by their offsets.
    flat = [(x, y, 0.753) for x in np.linspace(0.32, 0.52, 5) for y in np.linspace(-0.05, 0.1, 5)]
    flap = [(0.42, -0.08, z) for z in np.linspace(0.76, 0.83, 5)]
    towel = ObjectGeometry("towel", np.array(flat + flap), {
        "height": 0.077, "length": 0.2, "width": 0.2, "depth": 0.2, "diameter": 0.2})
    request = request_for_step(library, "MoveTo", "towel", meta="Fold", target="towel")
    centre = GroundedKeypoint("target_point", [0.42, 0.0, 0.755], [0.0, 0.0, 1.0])
    step = grounded(library, request, [centre], towel, towel)
    tool = Pose("tcp", "base_link", [0.42, -0.08, 0.85], DOWN)
    plan = instantiator.instantiate(step, "right", tool, np.random.default_rng(0))
    assert [w.stage for w in plan.waypoints] == ["fold_over", "fold_down"]
    stages = step.artifact["spec"]["template"]["stages"]
    assert (stages["fold_over"]["offset"], stages["fold_down"]["offset"]) == ("medium", "close")
    over = offset_range(library.offset_classes["medium"], 0.2, "held.width")
    fold_over, fold_down = (w.pose.position for w in plan.waypoints)
    np.testing.assert_allclose(fold_over[:2], [0.42, 0.0], atol=1e-9)
    assert 0.755 + over.low_m <= fold_over[2] <= 0.755 + over.high_m
    down = offset_range(library.offset_classes["close"], 0.077, "held.height")
    assert 0.755 + down.low_m <= fold_down[2] <= 0.755 + down.high_m


def test_a_press_well_above_the_table_is_not_a_touch_stage(library: SkillLibrary) -> None:
    instantiator = TemplateInstantiator(library, contact_points=FINGERTIPS)
    button = cylinder("push button", 0.45, 0.0, 0.02, 0.03)
    request = request_for_step(library, "Press", "push button")
    top = GroundedKeypoint("press_point", [0.45, 0.0, 0.78], [0.0, 0.0, 1.0])
    plan = instantiator.instantiate(grounded(library, request, [top], None, button), "right",
                                    START, np.random.default_rng(0))
    assert plan.touch_stages == frozenset()


def test_a_stage_placing_a_point_the_robot_does_not_name_is_refused(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Press", "push button")
    top = GroundedKeypoint("press_point", [0.45, 0.0, 0.78], [0.0, 0.0, 1.0])
    step = grounded(library, request, [top], None, cylinder("push button", 0.45, 0, 0.02, 0.03))
    with pytest.raises(CompileError) as caught:
        instantiator.instantiate(step, "right", START, np.random.default_rng(0))
    assert str(caught.value) == ("step 0 (Press): stage pre_press places the fingertips, "
                                 "which this robot does not name; it names tool_center")


def test_carries_may_turn_about_the_vertical_and_contact_stages_may_not(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    step = grounded(library, request, side_contacts(cup(), 0.045), cup())
    plan = instantiator.instantiate(step, "left", START, np.random.default_rng(0))
    # Only the lift after the grasp carries; the stand-offs, the grasp and the retract
    # along the approach keep the tool's turn.
    assert {w.stage: w.yaw_tolerance_deg for w in plan.waypoints} == {
        "pre_grasp2": 0.0, "pre_grasp1": 0.0, "grasp": 0.0, "post_grasp": CARRY_YAW_DEG,
        "retract": 0.0}


def test_least_offsets_take_each_class_at_its_low_end(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    step = grounded(library, request, side_contacts(cup(), 0.045), cup())
    sampled, least = (
        instantiator.instantiate(step, "left", START, np.random.default_rng(3),
                                 least_offsets=least)
        for least in (False, True))
    stages = step.artifact["spec"]["template"]["stages"]
    far = offset_range(library.offset_classes[stages["pre_grasp2"]["offset"]], 0.09,
                       "held.height")
    grasp = least.waypoints[2].pose.position
    stand_off = float(np.linalg.norm(least.waypoints[0].pose.position - grasp))
    assert stand_off == pytest.approx(far.low_m)
    assert float(np.linalg.norm(sampled.waypoints[0].pose.position - grasp)) > far.low_m
    # The tolerances are the sampled plan's.
    assert [w.position_tolerance_m for w in least.waypoints] == \
        [w.position_tolerance_m for w in sampled.waypoints]


@pytest.mark.parametrize(
    ("keypoint", "message"),
    [
        (
            GroundedKeypoint("grasp_left", [np.nan, 0.0, 0.8]),
            "step 0 (Grasp): keypoint grasp_left has NaN or infinite values is 'non-finite'",
        ),
        (
            GroundedKeypoint("grasp_left", [5.0, 0.0, 0.8]),
            "step 0 (Grasp): keypoint grasp_left lies outside the robot's frame (beyond 2.0 m) "
            "is 5.0",
        ),
        (
            GroundedKeypoint("grasp_left", [0.45, 0.2, 0.8], [0.0, 0.0, 0.0]),
            "step 0 (Grasp): the normal at grasp_left has length is 0.0",
        ),
    ],
)
def test_bad_grounding_is_refused_with_the_step_and_value(
    library: SkillLibrary,
    instantiator: TemplateInstantiator,
    keypoint: GroundedKeypoint,
    message: str,
) -> None:
    request = request_for_step(library, "Grasp", "black cup")
    right = GroundedKeypoint("grasp_right", [0.45, 0.1, 0.8])
    with pytest.raises(GroundingInvalid) as caught:
        instantiator.instantiate(
            grounded(library, request, [keypoint, right], cup()),
            "left",
            START,
            np.random.default_rng(0),
        )
    assert str(caught.value) == message


def test_zero_scale_and_missing_keypoint(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    request = request_for_step(library, "Grasp", "black cup")
    flat = ObjectGeometry("black cup", cup().points, {**cup().dimensions, "height": 0.0})
    with pytest.raises(CompileError) as caught:
        instantiator.instantiate(
            grounded(library, request, side_contacts(cup(), 0.04), flat),
            "left",
            START,
            np.random.default_rng(0),
        )
    assert str(caught.value) == (
        "scale reference held.height of black cup is 0.0 m; it must be a positive length"
    )
    with pytest.raises(CompileError) as caught:
        instantiator.instantiate(
            grounded(library, request, side_contacts(cup(), 0.04)[:1], cup()),
            "left",
            START,
            np.random.default_rng(0),
        )
    assert str(caught.value) == (
        "step 0 (Grasp) has no grounded keypoint 'grasp_right'; grounded: grasp_left"
    )


def near_far_contacts(geometry: ObjectGeometry, height: float) -> list[GroundedKeypoint]:
    """The wall points nearest and farthest from the robot (along x here, the object on y = 0)."""
    centre = geometry.centroid
    radius = geometry.dimensions["diameter"] / 2.0
    z = geometry.points[:, 2].min() + height
    return [
        GroundedKeypoint("grasp_left", [centre[0] - radius, centre[1], z], [-1.0, 0.0, 0.0]),
        GroundedKeypoint("grasp_right", [centre[0] + radius, centre[1], z], [1.0, 0.0, 0.0]),
    ]


@pytest.mark.parametrize(
    ("arm", "shoulder_y", "approach_y"), [("left", 0.33, -1.0), ("right", -0.33, 1.0)]
)
def test_side_grasp_comes_in_from_the_arms_shoulder(
    library: SkillLibrary,
    instantiator: TemplateInstantiator,
    arm: str,
    shoulder_y: float,
    approach_y: float,
) -> None:
    middle = cylinder("juice carton", 0.45, 0.0, 0.045, 0.09)
    request = side_grasp_request(library, "juice carton")
    step = grounded(library, request, near_far_contacts(middle, 0.045), middle)
    shoulder = np.array([0.11, shoulder_y, 1.0])
    plan = instantiator.instantiate(step, arm, START, np.random.default_rng(0), None, shoulder)
    grasp = plan.waypoints[2].pose
    # Level, across the body from the arm's own side, perpendicular to the contacts' line.
    np.testing.assert_allclose(grasp.rotation[:, 0], [0.0, approach_y, 0.0], atol=1e-9)
    np.testing.assert_allclose(abs(grasp.rotation[:, 1]), [1.0, 0.0, 0.0], atol=1e-9)
    assert plan.waypoints[0].pose.position[1] * approach_y < 0.0  # the stand-off is on its side


def test_a_tilt_over_the_target_tips_toward_the_lip(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("box", 0.45, -0.10, 0.08, 0.10)
    over = cylinder("cup", 0.45, -0.10, 0.04, 0.09, table=0.95)  # carried over the box
    held_at = Pose("tcp", "base_link", [0.45, -0.10, 0.99], DOWN)
    request = request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    lip = GroundedKeypoint("pivot", [0.49, -0.10, 1.04])  # the lip in +x
    plan = instantiator.instantiate(
        grounded(library, request, [lip], over, box), "left", held_at, np.random.default_rng(0)
    )
    tilted = plan.waypoints[7].pose
    # About cross(z, +x) = +y by 110 degrees: the top turns toward the lip's side.
    expected = Rotation.from_rotvec([0.0, np.radians(110.0), 0.0]).as_matrix() @ DOWN
    np.testing.assert_allclose(tilted.rotation, expected, atol=1e-9)
    assert np.linalg.norm(tilted.position - lip.position) == pytest.approx(
        np.linalg.norm(held_at.position - lip.position)
    )


def test_a_tilt_with_nowhere_to_tip_is_refused(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("box", 0.45, -0.10, 0.08, 0.10)
    over = cylinder("cup", 0.45, -0.10, 0.04, 0.09, table=0.95)
    held_at = Pose("tcp", "base_link", [0.45, -0.10, 0.99], DOWN)
    request = request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    centre = GroundedKeypoint("pivot", [0.45, -0.10, 1.04])
    step = grounded(library, request, [centre], over, box)
    with pytest.raises(CompileError) as caught:
        instantiator.instantiate(step, "left", held_at, np.random.default_rng(0))
    assert str(caught.value) == (
        "step 0 (Rotate): no direction to tilt toward: the held object is over the target "
        "and its pivot over its centre"
    )


def test_a_side_held_object_over_the_target_tilts_by_turning_the_wrist(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("box", 0.55, 0.10, 0.08, 0.10)
    over = cylinder("cup", 0.55, 0.10, 0.04, 0.09, table=0.90)
    # Held from the side: approach +y (level), closing along x (the tool z points down).
    level = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]).T
    held_at = Pose("tcp", "base_link", [0.55, 0.10, 0.945], level)
    request = request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    lip = GroundedKeypoint("pivot", [0.57, 0.14, 0.99])  # toward +x and +y
    plan = instantiator.instantiate(
        grounded(library, request, [lip], over, box), "right", held_at, np.random.default_rng(0)
    )
    tilted = plan.waypoints[7].pose
    # About the approach (+y): the approach stays put, the top tips toward +x (the lip's side).
    expected = Rotation.from_rotvec([0.0, np.radians(110.0), 0.0]).as_matrix() @ level
    np.testing.assert_allclose(tilted.rotation, expected, atol=1e-9)
    np.testing.assert_allclose(tilted.rotation[:, 0], [0.0, 1.0, 0.0], atol=1e-9)


def _leaning(lean_y: float) -> np.ndarray:
    """A rim pinch's tool: closing along x, the approach 30 degrees from straight down,
    leaning toward `lean_y` (+1 or -1) in y."""
    lean = np.radians(30.0)
    approach = np.array([0.0, lean_y * np.sin(lean), -np.cos(lean)])
    closing = np.array([1.0, 0.0, 0.0])
    return np.column_stack([approach, closing, np.cross(approach, closing)])


def test_a_leaning_hold_over_the_target_tips_about_its_closing_axis_toward_the_lean(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("box", 0.45, -0.22, 0.09, 0.07)
    # Pinched at its near rim over the box: the cup's centre 4 cm from the box's, inside it.
    over = cylinder("cup", 0.49, -0.22, 0.045, 0.085, table=0.88)
    held_at = Pose("tcp", "base_link", [0.447, -0.22, 0.961], _leaning(-1.0))
    request = request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    lip = GroundedKeypoint("pivot", [0.49, -0.265, 0.965])
    plan = instantiator.instantiate(
        grounded(library, request, [lip], over, box), "right", held_at, np.random.default_rng(0)
    )
    stages = [w.stage for w in plan.waypoints]
    assert stages == ["tilt"] * 8 + ["pour_hold"] + ["untilt"] * 8
    tilted = plan.waypoints[7].pose
    # About +x through the tool centre: the wrist's pitch that keeps the pinch, the top
    # tipping toward -y, where the approach leaned.
    expected = Rotation.from_rotvec([np.radians(110.0), 0.0, 0.0]).as_matrix() @ held_at.rotation
    np.testing.assert_allclose(tilted.rotation, expected, atol=1e-9)
    np.testing.assert_allclose(tilted.position, held_at.position, atol=1e-9)
    # On the way, the tool rises where the cup's body would swing below where it started
    # (its bottom's edge, 81 mm under the rim, turned 45 deg reaches 89 mm under it).
    local = (over.points - held_at.position) @ held_at.rotation
    start_low = float(over.points[:, 2].min())
    rises, lows = [], []
    for waypoint in plan.waypoints:
        pose = waypoint.pose
        lows.append(float((local @ pose.rotation.T)[:, 2].min()) + float(pose.position[2]))
        rises.append(float(pose.position[2] - held_at.position[2]))
    assert min(lows) == pytest.approx(start_low, abs=1e-9)
    assert 0.005 < max(rises) < 0.012
    # The untilt turns back about the same line, to where the tilt began.
    back = plan.waypoints[-1].pose
    np.testing.assert_allclose(back.rotation, held_at.rotation, atol=1e-9)
    np.testing.assert_allclose(back.position, held_at.position, atol=1e-9)


def test_a_carry_over_the_target_turns_a_lean_to_the_arms_side_and_brings_the_cup_over_it(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    box = cylinder("box", 0.45, -0.22, 0.09, 0.07)
    # The right arm pinched the cup's far rim leaning toward +y, the robot's middle.
    cup_on_table = cylinder("cup", 0.30, -0.05, 0.045, 0.085, table=0.80)
    holding = Pose("tcp", "base_link", [0.343, -0.05, 0.881], _leaning(1.0))
    request = request_for_step(library, "MoveTo", "cup", meta="Pour", target="box")
    anchor = GroundedKeypoint("target_point", [0.45, -0.22, 0.82])
    shoulder = np.array([0.11, -0.335, 1.0])
    plan = instantiator.instantiate(
        grounded(library, request, [anchor], cup_on_table, box), "right", holding,
        np.random.default_rng(0), None, shoulder)
    transit = next(w for w in plan.waypoints if w.stage == "transit")
    # Turned about the vertical until the lean points to -y, the arm's own side, and
    # LEAN_BACK_DEG back toward the robot: from +90 deg to -100 deg.
    turn = Rotation.from_euler("z", -100.0 - 90.0, degrees=True).as_matrix()
    np.testing.assert_allclose(transit.pose.rotation, turn @ holding.rotation, atol=1e-9)
    lean = np.degrees(np.arctan2(transit.pose.rotation[1, 0], transit.pose.rotation[0, 0]))
    assert lean == pytest.approx(-90.0 - LEAN_BACK_DEG)
    # The cup's centre, not the tool, over the anchor; and its yaw held there.
    centre = transit.pose.position + turn @ (cup_on_table.centroid - holding.position)
    np.testing.assert_allclose(centre[:2], [0.45, -0.22], atol=1e-9)
    assert transit.yaw_tolerance_deg == 0.0


def test_a_carry_keeps_a_pinch_across_a_sloping_wall_as_it_is(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    # A bowl's rim pinched across its 31-degree wall: the closing axis tilts with the wall
    # and the approach, square to it, 31 degrees off vertical. Not a lean toward a lip.
    box = cylinder("box", 0.45, -0.22, 0.09, 0.07)
    bowl = cylinder("bowl", 0.30, -0.05, 0.06, 0.05, table=0.80)
    wall = np.radians(31.0)
    closing = np.array([0.0, np.cos(wall), np.sin(wall)])
    approach = np.array([0.0, np.sin(wall), -np.cos(wall)])
    holding = Pose("tcp", "base_link", [0.30, 0.005, 0.86],
                   np.column_stack([approach, closing, np.cross(approach, closing)]))
    request = request_for_step(library, "MoveTo", "bowl", meta="Place", target="box")
    anchor = GroundedKeypoint("target_point", [0.45, -0.22, 0.82])
    plan = instantiator.instantiate(
        grounded(library, request, [anchor], bowl, box), "right", holding,
        np.random.default_rng(0), None, np.array([0.11, -0.335, 1.0]))
    transit = next(w for w in plan.waypoints if w.stage == "transit").pose
    np.testing.assert_allclose(transit.rotation, holding.rotation, atol=1e-9)


def _rim_pinch(library: SkillLibrary, inner_y: float = 0.15) -> GroundedStep:
    """The Pour's grasp of `cup()` pinching its far rim's 4 mm wall, closing along x (the
    inner contact at `inner_y`)."""
    held = cup()
    top = float(held.points[:, 2].max())
    outer = GroundedKeypoint("grasp_left", [0.495, 0.15, top], [1.0, 0.0, 0.0])
    inner = GroundedKeypoint("grasp_right", [0.491, inner_y, top], [-1.0, 0.0, 0.0])
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    return grounded(library, request, [outer, inner], held)


def test_a_rim_pinch_leans_the_other_way_as_flips_2_and_3(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    # Flips 0 and 1 lean toward the side the shoulder sees the cup from, flips 2 and 3 the
    # other way.
    step = _rim_pinch(library)
    held = cup()
    assert TemplateInstantiator.leans_both_ways(step)
    shoulder = np.array([0.11, 0.335, 1.0])
    approaches, closings = [], []
    for flip in range(4):
        plan = instantiator.instantiate(step, "left", START, np.random.default_rng(0), flip,
                                        shoulder)
        assert plan.grasp_flip == flip
        grasp = next(w for w in plan.waypoints if w.stage == "grasp").pose.rotation
        approaches.append(grasp[:, 0])
        closings.append(grasp[:, 1])
    assert approaches[0] == pytest.approx(approaches[1])
    assert approaches[2] == pytest.approx(approaches[3])
    assert approaches[0][1] == pytest.approx(-0.5)  # from y 0.335 toward the cup at 0.15
    assert approaches[2] == pytest.approx(approaches[0] * np.array([1.0, -1.0, 1.0]))
    assert closings[1] == pytest.approx(-closings[0]) and closings[3] == pytest.approx(
        -closings[2])
    side = request_for_step(library, "Grasp", "black cup", meta="Pick")
    assert not TemplateInstantiator.leans_both_ways(
        grounded(library, side, side_contacts(held, 0.045), held))


def test_a_thin_wall_is_pinched_along_its_normals_not_its_contacts_line(
    library: SkillLibrary, instantiator: TemplateInstantiator
) -> None:
    # The inner contact lies 1.5 mm aside across the 4 mm wall: its own line would turn the
    # closing axis 21 deg off the wall's normal, along which the pads now close.
    step = _rim_pinch(library, inner_y=0.1515)
    plan = instantiator.instantiate(step, "left", START, np.random.default_rng(0), 0,
                                    np.array([0.11, 0.335, 1.0]))
    grasp = next(w for w in plan.waypoints if w.stage == "grasp").pose
    assert abs(float(grasp.rotation[0, 1])) == pytest.approx(1.0)
    np.testing.assert_allclose(grasp.position[:2], [0.493, 0.15075], atol=1e-9)


def _hand_and_keep(library: SkillLibrary, model: RobotModel
                   ) -> tuple[TemplateInstantiator, float]:
    """The R1-Lite's hand (`_with_hand`) and the scene check's keep it measures [m]."""
    instantiator = _with_hand(library, model)
    assert instantiator.palm is not None
    return instantiator, instantiator.palm.keep_m


def _hanging_towel(x: float, y: float, hang: float = 0.09) -> ObjectGeometry:
    """A towel pinched at its edge and hanging: a vertical sheet 60 mm wide from the tool
    (at z 0.95) down `hang` [m]."""
    across, down = np.meshgrid(np.linspace(-0.03, 0.03, 13), np.linspace(0.0, hang, 19))
    points = np.column_stack([np.full(across.size, x), y + across.ravel(),
                              0.95 - down.ravel()])
    return ObjectGeometry("blue towel", points, {"height": hang, "length": 0.06,
                                                 "width": 0.06, "depth": 0.002})


def _settle_over(library: SkillLibrary, instantiator: TemplateInstantiator,
                 target: ObjectGeometry, spot: tuple[float, float], meta: str = "Place"
                 ) -> tuple[float, float, float]:
    """The settle's tool height of a carry of the hanging towel over `spot` on `target`,
    and the settle's offset range [m]."""
    towel = _hanging_towel(0.45, 0.10)
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.95], DOWN)
    move = request_for_step(library, "MoveTo", "blue towel", meta=meta, target="brown box")
    kp = GroundedKeypoint("target_point", [*spot, target.top])
    step = grounded(library, move, [kp], towel, target)
    plan = instantiator.instantiate(step, "left", holding, np.random.default_rng(1))
    settle = step.artifact["spec"]["template"]["stages"]["settle"]["offset"]
    offsets = offset_range(library.offset_classes[settle], 0.09, "held.height")
    return float(plan.waypoints[-1].pose.position[2]), offsets.low_m, offsets.high_m


def test_a_settle_before_letting_go_brings_the_held_object_down_into_the_container(
    library: SkillLibrary, model: RobotModel,
) -> None:
    instantiator, keep = _hand_and_keep(library, model)
    box = open_box("brown box", 0.40, -0.20, (0.18, 0.14), 0.07)  # floor 0.75, rim 0.82
    # Over the floor's middle: the towel's lowest edge (90 mm under the tool) the settle's
    # offset over the floor, not over the rim; the fingers (20 mm) still over the rim.
    middle, low, high = _settle_over(library, instantiator, box, (0.40, -0.20))
    assert low - 1e-9 <= middle - 0.09 - 0.75 <= high + 1e-9
    assert middle - 0.020 >= 0.82 + keep + FINGER_OVER_M
    # Near a wall (the sheet's edge 10 mm in from it, within the 15 mm a held object may
    # sway): the wall's top by the keep.
    walled, _, _ = _settle_over(library, instantiator, box, (0.40, -0.20 - 0.07 + 0.040))
    assert walled - 0.09 == pytest.approx(0.82 + keep)
    # A solid target (no hollow under the spot) and a pour's carry keep the rim's rule:
    # the lowest edge over the top by the offset.
    solid = cylinder("brown box", 0.40, -0.20, 0.02, 0.07)
    over_solid, low, high = _settle_over(library, instantiator, solid, (0.40, -0.20))
    assert low - 1e-9 <= over_solid - 0.09 - 0.82 <= high + 1e-9
    pour, low, _ = _settle_over(library, instantiator, box, (0.40, -0.20), meta="Pour")
    assert pour - 0.09 >= 0.82 + low - 1e-9


def test_a_settle_onto_a_cones_tip_or_beside_a_brick_in_the_box_stays_over_their_tops(
    library: SkillLibrary, model: RobotModel,
) -> None:
    instantiator, keep = _hand_and_keep(library, model)
    # A steep cone (10 cm tall, 4 cm base radius): within 10 mm of its tip the surface
    # drops 25 mm, but its tip is its top; no hollow.
    angles, rise = np.meshgrid(np.linspace(0.0, 2.0 * np.pi, 36), np.linspace(0.0, 1.0, 41))
    radius = 0.04 * (1.0 - rise.ravel())
    cone = ObjectGeometry("orange cone", np.column_stack([
        0.40 + radius * np.cos(angles.ravel()), -0.20 + radius * np.sin(angles.ravel()),
        0.75 + 0.10 * rise.ravel()]), {"height": 0.10, "diameter": 0.08})
    onto_tip, low, high = _settle_over(library, instantiator, cone, (0.40, -0.20))
    assert low - 1e-9 <= onto_tip - 0.09 - 0.85 <= high + 1e-9
    # A 50 mm brick on the box's floor 5 mm beside where a towel hanging 12 cm comes down:
    # its lowest edge clears the brick's top (0.80) by the offset and keep at least.
    box = open_box("brown box", 0.40, -0.20, (0.18, 0.14), 0.07)
    brick = cylinder("red lego", 0.40 + 0.005 + 0.015, -0.20, 0.015, 0.05)
    towel = _hanging_towel(0.45, 0.10, hang=0.12)
    holding = Pose("tcp", "base_link", [0.45, 0.10, 0.95], DOWN)
    move = request_for_step(library, "MoveTo", "blue towel", meta="Place", target="brown box")
    kp = GroundedKeypoint("target_point", [0.40, -0.20, 0.82])
    alone = grounded(library, move, [kp], towel, box)

    def settle(step: GroundedStep) -> float:
        plan = instantiator.instantiate(step, "left", holding, np.random.default_rng(1),
                                        least_offsets=True)
        return float(plan.waypoints[-1].pose.position[2])

    assert settle(alone) - 0.12 < 0.80  # the floor's offset alone would bring it lower
    assert settle(replace(alone, obstacles=(brick,))) - 0.12 >= 0.80 + keep - 1e-9


def test_a_carry_lifts_what_it_holds_clear_of_the_table_by_the_checks_keep(
    library: SkillLibrary, model: RobotModel,
) -> None:
    # A flat rope 12 mm thick, held by its middle 1 mm over the table, its 29 cm lying
    # level: the Pick's lift by its height would leave it inside the scene check's keep of
    # the table, which the carry's first turn takes a corner of it into.
    instantiator = _with_hand(library, model)
    rope = cylinder("red rope", 0.45, -0.30, 0.145, 0.012, table=0.751)
    tool = Pose("tcp", "base_link", [0.45, -0.30, 0.757], DOWN)
    lift = request_for_step(library, "MoveTo", "red rope", meta="Pick")
    plan = instantiator.instantiate(grounded(library, lift, [], rope), "left", tool,
                                    np.random.default_rng(1))
    (end,) = plan.waypoints
    lowest = 0.751 + (end.pose.position[2] - tool.position[2])  # it rises with the tool
    keep = PalmClearance.of(model, "left", SceneCheckOptions()).keep_m
    assert lowest == pytest.approx(0.75 + keep + FINGER_OVER_M)
    # A brick held 3 cm up is lifted by its own offset alone.
    brick = cylinder("red lego", 0.45, -0.30, 0.016, 0.02, table=0.80)
    up = instantiator.instantiate(
        grounded(library, request_for_step(library, "MoveTo", "red lego", meta="Pick"), [],
                 brick), "left", Pose("tcp", "base_link", [0.45, -0.30, 0.81], DOWN),
        np.random.default_rng(1)).waypoints[0]
    assert up.pose.position[2] - 0.81 < 0.03
