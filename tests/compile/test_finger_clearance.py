"""A grasp's pads kept clear of the table: raised straight up until their lowest corner is
the clearance above it; an object too low for that grasped with the fingertips just over
the table (said, for the scene check); refused where not even that holds it."""

import numpy as np
import pytest

from maniskill.compile.finger_clearance import (
    CONTENTS_EXTRA_M,
    FingerClearance,
    PadsOffObject,
    gathered_width,
    pinches_along_surface,
)
from maniskill.robot.geometry_spec import FingerPadSpec
from maniskill.robot.pose import Pose

#: The R1-Lite's pads (robots/r1lite/robot.yaml): 40 mm long, 20 mm high, 8 mm thick.
PAD = FingerPadSpec(start=0.01, end=0.05, thickness=0.008, height=0.02, friction=1.2)
TABLE = 0.75
#: A top-down tool: x (the approach) down, y (closing) along the world's y.
DOWN = np.column_stack([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
#: A side tool: x along the world's x, level; z up.
LEVEL = np.eye(3)


def _pose(z: float, rotation: np.ndarray) -> Pose:
    return Pose("tcp", "base_link", np.array([0.4, 0.0, z]), rotation)


def test_a_top_down_grasp_low_on_a_brick_is_raised_until_the_fingertips_clear_the_table() -> None:
    fingers = FingerClearance(PAD)
    # Contacts 15 mm up a 33 mm brick: the fingertips (20 mm past the tool) 5 mm into it.
    height = fingers.raised(_pose(TABLE + 0.015, DOWN), 0.05, TABLE, (TABLE, TABLE + 0.033),
                            0, "Grasp")
    raised = height.pose
    assert not height.touches_table
    assert raised.position[2] == pytest.approx(TABLE + 0.020 + 0.006)
    assert np.allclose(raised.rotation, DOWN) and np.allclose(raised.position[:2], [0.4, 0.0])


def test_a_grasp_already_clear_is_left_where_it_is() -> None:
    pose = _pose(TABLE + 0.05, DOWN)
    height = FingerClearance(PAD).raised(pose, 0.05, TABLE, (TABLE, TABLE + 0.1), 0, "Grasp")
    assert height.pose is pose and not height.touches_table


def test_a_side_grasp_is_raised_by_the_pads_half_height() -> None:
    raised = FingerClearance(PAD).raised(_pose(TABLE + 0.01, LEVEL), 0.05, TABLE,
                                         (TABLE, TABLE + 0.1), 0, "Grasp").pose
    assert raised.position[2] == pytest.approx(TABLE + 0.010 + 0.006)


def test_a_pen_too_low_for_the_pads_is_grasped_with_the_fingertips_over_the_table() -> None:
    # A 12 mm pen held at its equator: with the fingers 6 mm clear the pads would cover
    # only 6 mm of it; the fingertips go to 2 mm over the table instead.
    height = FingerClearance(PAD).raised(_pose(TABLE + 0.006, DOWN), 0.03, TABLE,
                                         (TABLE, TABLE + 0.012), 3, "Grasp")
    assert height.touches_table
    assert height.pose.position[2] == pytest.approx(TABLE + 0.002 + 0.020)


def test_a_sheet_too_thin_for_the_fingertips_is_refused_with_what_they_would_cover() -> None:
    with pytest.raises(PadsOffObject) as caught:
        FingerClearance(PAD).raised(_pose(TABLE + 0.0015, DOWN), 0.03, TABLE,
                                    (TABLE, TABLE + 0.003), 3, "Grasp")
    assert str(caught.value) == (
        "with the fingertips 2 mm over the table the pads cover 0.0 mm of "
        "the object's 3.0 mm height up from below its contacts (need 4 mm)")


def test_a_cloth_pinched_on_its_top_is_held_by_the_fold_its_pads_gather() -> None:
    # A 6 mm towel sunk 0.1 mm into the table: the fingertips 2 mm over it cover 3.9 mm of
    # its height, short of the 4 mm a rigid flat object needs; gathered, it is held.
    towel = (TABLE - 0.0001, TABLE + 0.0059)
    pose = _pose(TABLE + 0.0059, DOWN)
    with pytest.raises(PadsOffObject):
        FingerClearance(PAD).raised(pose, 0.08, TABLE, towel, 0, "Grasp")
    height = FingerClearance(PAD).raised(pose, 0.08, TABLE, towel, 0, "Grasp", gathers=True)
    assert height.touches_table
    assert height.pose.position[2] == pytest.approx(TABLE + 0.002 + 0.020)


def test_a_gathered_cloth_is_two_layers_of_its_thickness_where_the_pads_pinch_it() -> None:
    # A 6 mm towel whose far end bulges 9 mm up where another hand pins it: the pads
    # 0.1 m away stop on two layers of the flat part, not of the bulge.
    flat = [(x, 0.0, z) for x in (0.0, 0.01, 0.02) for z in (TABLE - 0.0001, TABLE + 0.0059)]
    bulge = [(0.1, 0.0, TABLE + 0.015)]
    points = np.array(flat + bulge)
    assert gathered_width(points, np.array([0.01, 0.0, TABLE]), 0.03) == pytest.approx(0.012)
    assert gathered_width(points, np.array([0.5, 0.0, TABLE]), 0.03) == pytest.approx(
        2 * 0.0151)  # nothing within reach: the whole sheet


def test_a_pinch_along_a_surface_has_both_normals_across_the_closing_axis() -> None:
    up, sideways = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    pose = _pose(TABLE, DOWN)  # closing along the world's y
    assert pinches_along_surface(pose, (up, up))
    assert not pinches_along_surface(pose, (sideways, -sideways))  # two faces: a grasp
    assert not pinches_along_surface(pose, (up, None))  # a normal unknown: not said


def test_the_pads_stop_on_a_sloped_wall_where_it_lies_between_them_not_at_its_contacts() -> None:
    # A 5 mm wall leaning 33° out, its rim 32 mm over the table, pinched top-down across it.
    lean = np.tan(np.radians(33.0))
    wall = np.array([[0.4, y + (z - TABLE) * lean, z]
                     for z in np.linspace(TABLE, TABLE + 0.032, 33)
                     for y in np.linspace(0.0, 0.005, 6)])
    rim = TABLE + 0.032
    # The tool 26 mm over the table: the pads reach 20 mm down, to 6 mm over it, so the
    # wall's 26 mm from there to the rim lies between them, leaning 17 mm across.
    middle = (0.038 * lean + 0.005) / 2
    pose = Pose("tcp", "base_link", np.array([0.4, middle, rim - 0.006]), DOWN)
    width = FingerClearance(PAD).grip_width(pose, 0.025, wall)
    assert width == pytest.approx(0.005 + 0.026 * lean, abs=0.001)
    assert FingerClearance(PAD).grip_width(_pose(TABLE + 0.2, DOWN), 0.025, wall) is None


def _brick(x: float, y: float, top: float) -> np.ndarray:
    """Points of a 3 cm brick whose top is at `top` [m], centred at (x, y)."""
    grid = np.linspace(-0.015, 0.015, 7)
    return np.array([[x + a, y + b, z] for a in grid for b in grid
                     for z in (top - 0.03, top - 0.015, top)])


def test_a_rim_pinch_over_a_brick_in_the_cup_is_raised_to_clear_it() -> None:
    fingers = FingerClearance(PAD)
    # A 9 cm cup's rim pinched 4 mm under its top (0.84): the pads reach down to 0.816; a
    # brick inside, 2 cm from the contacts, stands to 0.810 (the keep reaches 0.820).
    grasp = _pose(0.836, DOWN)
    brick = _brick(0.4, 0.02, 0.810)
    floor = fingers.contents_floor(grasp, 0.03, [brick], keep_m=0.010)
    assert floor == pytest.approx(0.810 + 0.010 + CONTENTS_EXTRA_M)
    height = fingers.raised(grasp, 0.03, TABLE, (TABLE, 0.84), 0, "Grasp", contents=floor)
    assert height.pose.position[2] - 0.020 == pytest.approx(floor)  # the pads' lowest corner
    assert not height.touches_table


def test_what_lies_beside_the_pads_or_out_of_their_reach_is_not_under_them() -> None:
    fingers = FingerClearance(PAD)
    grasp = _pose(0.836, DOWN)
    # Taller than the pads' top (a neighbour beside them), or 5 cm aside (past the keep).
    tall, aside = _brick(0.4, 0.02, 0.90), _brick(0.4, 0.08, 0.817)
    assert fingers.contents_floor(grasp, 0.03, [tall, aside], keep_m=0.010) is None


def test_contents_the_raised_pads_could_not_clear_while_holding_leave_the_table_raise() -> None:
    fingers = FingerClearance(PAD)
    # A brick up to 2 mm under the rim: clearing it would leave the pads over the rim
    # (their lowest corner at 0.854), so only the table is cleared (the scene check decides).
    grasp = _pose(0.836, DOWN)
    floor = fingers.contents_floor(grasp, 0.03, [_brick(0.4, 0.02, 0.838)], keep_m=0.010)
    assert floor is not None
    height = fingers.raised(grasp, 0.03, TABLE, (TABLE, 0.84), 0, "Grasp", contents=floor)
    assert height.pose.position[2] == pytest.approx(0.836)
