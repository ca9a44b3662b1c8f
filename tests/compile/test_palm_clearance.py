"""A grasp backed off along its approach until the palm keeps clear of the grasped object:
measured on the real R1-Lite hand, kept as the scene check's margin and inflation, refused
where the pads would no longer hold the object."""

import numpy as np
import pytest

from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.compile.palm_clearance import PalmClearance, PalmOnObject, palm_distance
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder
from tests.compile.test_finger_clearance import DOWN, LEVEL, PAD, TABLE

#: The R1-Lite's palm: the gripper box's face, 37 mm short of the tool point
#: (robot.yaml: tcp at 66.89 mm along the gripper link, its box to 30 mm).
PALM = 0.06689 - 0.030


def _clearance() -> PalmClearance:
    return PalmClearance(PAD, PALM, keep_m=0.010)


def test_the_palm_is_measured_on_the_hands_own_shapes(model: RobotModel) -> None:
    assert palm_distance(model, "left") == pytest.approx(PALM, abs=1e-6)
    assert palm_distance(model, "right") == pytest.approx(PALM, abs=1e-6)
    options = SceneCheckOptions()
    assert PalmClearance.of(model, "left", options).keep_m == pytest.approx(
        options.margin + options.inflation)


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
