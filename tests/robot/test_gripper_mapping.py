"""Gripper opening [m] <-> finger joints [m] <-> the robot's 0..100 stroke (100 = open)."""

import pytest

from maniskill.robot import RobotSpec, UnknownGroupError


@pytest.mark.parametrize("side", ["left", "right"])
def test_mapping_round_trips(robot_spec: RobotSpec, side: str) -> None:
    gripper = robot_spec.gripper(side)
    assert gripper.fingers == (f"{side}_gripper_finger_joint1", f"{side}_gripper_finger_joint2")
    assert gripper.max_opening == 0.1
    assert gripper.stroke(0.0) == 0.0 and gripper.stroke(0.1) == 100.0
    assert gripper.stroke(0.05) == pytest.approx(50.0)
    for opening in (0.0, 0.012, 0.06, 0.1):
        first, second = gripper.finger_positions(opening)
        assert (first, second) == pytest.approx((opening / 2, -opening / 2))
        assert gripper.opening(first, second) == pytest.approx(opening)
        assert gripper.opening_for_stroke(gripper.stroke(opening)) == pytest.approx(opening)


def test_out_of_range_is_clamped(robot_spec: RobotSpec) -> None:
    gripper = robot_spec.gripper("left")
    assert gripper.finger_positions(0.2) == (0.05, -0.05)
    assert gripper.finger_positions(-0.01) == (0.0, -0.0)
    assert gripper.opening_for_stroke(150.0) == 0.1
    assert gripper.stroke(-1.0) == 0.0


def test_finger_positions_are_within_the_joint_limits(robot_spec: RobotSpec) -> None:
    for side in ("left", "right"):
        gripper = robot_spec.gripper(side)
        first, second = (robot_spec.facts.joint(name) for name in gripper.fingers)
        for opening in (0.0, gripper.max_opening):
            q1, q2 = gripper.finger_positions(opening)
            assert first.lower <= q1 <= first.upper and second.lower <= q2 <= second.upper


def test_unknown_side(robot_spec: RobotSpec) -> None:
    with pytest.raises(UnknownGroupError) as error:
        robot_spec.gripper("middle")
    assert str(error.value) == "unknown gripper side 'middle'; known: left, right"
