"""A grasp backed off along its approach until the hand keeps clear of the grasped object's
points: measured on the real R1-Lite hand's shapes, kept as the scene check's margin and
inflation, refused where the pads would no longer hold the object."""

import numpy as np
import pytest

from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.compile.palm_clearance import PalmClearance, PalmOnObject
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model
from tests.compile.grounding_helpers import cylinder
from tests.compile.test_finger_clearance import DOWN, LEVEL, TABLE

#: The R1-Lite's palm: the gripper box's face, 37 mm short of the tool point
#: (robot.yaml: tcp at 66.89 mm along the gripper link, its box to 30 mm).
PALM = 0.06689 - 0.030


def _clearance() -> PalmClearance:
    return PalmClearance.of(load_robot_model(), "left", SceneCheckOptions())


def test_the_hand_is_the_gripper_box_and_the_wrist_camera_in_the_tool_frame(
        model: RobotModel) -> None:
    options = SceneCheckOptions()
    for arm in ("left", "right"):
        hand = PalmClearance.of(model, arm, options)
        assert [box.name for box in hand.hand] == [f"{arm}_gripper_link_0", f"{arm}_D405_link_0"]
        palm = hand.hand[0]
        # Its face nearest the fingers, 37 mm short of the tool point along the approach.
        assert float(palm.centre[0] + palm.half_extents[0]) == pytest.approx(-PALM, abs=1e-6)
        assert hand.keep_m == pytest.approx(options.margin + options.inflation)


def test_a_top_down_grasp_deep_in_a_tall_object_is_raised_until_the_palm_clears_it() -> None:
    mug = cylinder("mug", 0.4, 0.0, 0.04, 0.095)
    # Contacts 60 mm up the 95 mm body: its top 35 mm over the tool, the palm 37 mm.
    pose = Pose("tcp", "base_link", np.array([0.4, 0.0, TABLE + 0.060]), DOWN)
    moved = _clearance().backed_off(pose, mug, 0.09, 0, "Grasp")
    assert moved.position[2] == pytest.approx(TABLE + 0.095 + 0.010 - PALM)
    assert np.allclose(moved.position[:2], [0.4, 0.0]) and np.allclose(moved.rotation, DOWN)


def test_a_side_grasp_at_a_bottles_axis_backs_away_from_it() -> None:
    bottle = cylinder("bottle", 0.4, 0.0, 0.035, 0.21)  # rings of points 30 mm apart
    pose = Pose("tcp", "base_link", np.array([0.4, 0.0, TABLE + 0.09]), LEVEL)
    moved = _clearance().backed_off(pose, bottle, 0.08, 0, "Grasp")
    # Its near side 35 mm behind the tool point: backed off to 35 + 10 - 37 mm.
    assert moved.position[0] == pytest.approx(0.4 - (0.035 + 0.010 - PALM))
    assert moved.position[1:] == pytest.approx([0.0, TABLE + 0.09])


def test_a_grasp_with_room_for_the_palm_stays_where_it_is() -> None:
    brick = cylinder("brick", 0.4, 0.0, 0.02, 0.033)
    pose = Pose("tcp", "base_link", np.array([0.4, 0.0, TABLE + 0.026]), DOWN)
    assert _clearance().backed_off(pose, brick, 0.05, 0, "Grasp") is pose


def test_a_grasp_that_would_leave_the_pads_off_the_object_is_refused() -> None:
    # A 5 mm plate taken across its middle, a 10 cm block standing on it 2 cm aside (beyond
    # the pads' 20 mm height, under the palm): clearing the block lifts the pads off the plate.
    plate = np.array([[x, y, z] for x in np.linspace(0.35, 0.45, 21)
                      for y in np.linspace(-0.02, 0.02, 9) for z in (TABLE, TABLE + 0.005)])
    block = np.array([[x, y, z] for x in (0.42, 0.44) for y in (-0.01, 0.01)
                      for z in (TABLE + 0.005, TABLE + 0.1)])
    pose = Pose("tcp", "base_link", np.array([0.4, 0.0, TABLE + 0.0025]), DOWN)
    with pytest.raises(PalmOnObject) as caught:
        _clearance().backed_off(pose, ObjectGeometry("plate", np.vstack([plate, block]), {}),
                                0.05, 3, "Grasp")
    assert str(caught.value) == (
        "the palm comes within the scene margin of the grasped object unless the grasp backs "
        "off 70.6 mm along its approach; there the pads overlap 0.0 mm of it (need 10 mm)")
    assert caught.value.step == 3


def test_a_rim_pinch_leaning_toward_its_lip_keeps_its_palm_over_the_open_cup() -> None:
    # The pour's cup: a wall 45 mm round and 85 mm tall, open at the top. Pinched at its far
    # rim 4 mm down, the approach leaning 30 degrees along the wall: the palm's lowest edge
    # is 21 mm over the tool point, 17 mm over the rim. The palm's plane would cut the
    # cup's box there; the hand's own box keeps 10 mm from every point.
    cup = cylinder("cup", 0.4, 0.0, 0.045, 0.085)
    lean = np.radians(30.0)
    approach = np.array([0.0, np.sin(lean), -np.cos(lean)])
    closing = np.array([1.0, 0.0, 0.0])
    rotation = np.column_stack([approach, closing, np.cross(approach, closing)])
    pose = Pose("tcp", "base_link", np.array([0.443, 0.0, TABLE + 0.081]), rotation)
    hand = _clearance()
    assert hand.backed_off(pose, cup, 0.025, 0, "Grasp") is pose
    assert hand.distance(pose, cup.points) == pytest.approx(0.017, abs=5e-4)
