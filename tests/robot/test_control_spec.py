"""robot.yaml's control section: gains for every servoed joint, the finger drive, loop timing,
and bad input named by file and field."""

from pathlib import Path

import pytest

from maniskill.robot import RobotFileError, RobotSpec, load_robot_spec


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def _error(robot_copy: Path) -> str:
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    return str(error.value).replace(str(robot_copy / "robot.yaml"), "robot.yaml")


def test_every_arm_and_torso_joint_has_gains(robot_spec: RobotSpec) -> None:
    control = robot_spec.control
    fingers = {f for gripper in robot_spec.grippers.values() for f in gripper.fingers}
    servoed = [j.name for j in robot_spec.facts.moving_joints if j.name not in fingers]
    assert list(control.joints) == servoed
    assert control.joints["left_arm_joint2"] == control.joints["right_arm_joint2"]
    assert control.joints["left_arm_joint2"].kp == 350.0
    assert (control.timestep, control.rate, control.steps_per_control) == (0.002, 250.0, 2)
    assert control.period == pytest.approx(0.004)
    assert 0.0 < control.fingers.force <= 100.0


def test_a_rate_that_is_not_a_whole_number_of_steps(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "  rate: 250.0\n", "  rate: 300.0\n")
    assert _error(robot_copy) == ("robot.yaml: field 'control.rate': a control period of 1/300 s "
                                  "is not a whole number of 0.002 s physics steps")


def test_missing_gains_are_listed(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "    arm_joint5: {kp: 40.0, kv: 3.0, armature: 0.03, "
          "damping: 0.3}\n", "")
    assert _error(robot_copy) == ("robot.yaml: field 'control.joints': no gains for: "
                                  "left_arm_joint5, right_arm_joint5")


def test_gains_for_an_unknown_joint(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "    arm_joint1: {", "    arm_joint7: {")
    message = _error(robot_copy)
    assert message.startswith("robot.yaml: field 'control.joints.arm_joint7': 'arm_joint7' names "
                              "no arm or torso joint (with or without a side prefix); known: "
                              "left_arm_joint1, ")


def test_finger_force_above_the_motor(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "force: 20.0}", "force: 150.0}")
    assert _error(robot_copy) == ("robot.yaml: field 'control.fingers.force': 150 N exceeds the "
                                  "motor limit 100 N of 'left_gripper_finger_joint1'")


def test_negative_armature(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "armature: 0.1, damping", "armature: -0.1, damping")
    assert _error(robot_copy) == ("robot.yaml: field 'control.joints.arm_joint1.armature': "
                                  "expected a number >= 0, got -0.1")


def test_zero_stiffness(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "{kp: 200.0,", "{kp: 0.0,")
    assert _error(robot_copy) == ("robot.yaml: field 'control.joints.arm_joint1.kp': expected a "
                                  "positive number, got 0")
