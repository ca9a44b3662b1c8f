"""The MuJoCo adapter: joint positions by name, frames, cameras, and its errors."""

from pathlib import Path

import numpy as np
import pytest

from maniskill.robot import RobotFileError, UnknownFrameError, UnknownJointError
from maniskill.sim import MujocoRobot


def test_set_joint_positions_by_name(mujoco_robot: MujocoRobot) -> None:
    before = mujoco_robot.frame_pose("left_tcp").position.copy()
    mujoco_robot.set_joint_positions({"left_arm_joint1": 0.3})
    assert mujoco_robot.joint_position("left_arm_joint1") == 0.3
    assert not np.allclose(mujoco_robot.frame_pose("left_tcp").position, before)
    assert mujoco_robot.joint_position("right_arm_joint1") == pytest.approx(0.691)
    mujoco_robot.reset("home")
    np.testing.assert_allclose(mujoco_robot.frame_pose("left_tcp").position, before)


def test_frames_in_another_frame(mujoco_robot: MujocoRobot) -> None:
    tcp = mujoco_robot.frame_pose("left_tcp", "left_gripper_link")
    np.testing.assert_allclose(tcp.position, [0.06689, 0.0, 0.0], atol=1e-12)
    assert tcp.reference == "left_gripper_link"
    camera = mujoco_robot.camera_pose("wrist_left", "left_D405_link")
    assert camera.distance_to(mujoco_robot.frame_pose("left_D405_optical_frame",
                                                      "left_D405_link")) == pytest.approx(
        (0.0, 0.0), abs=1e-9)


def test_errors_name_the_choices(mujoco_robot: MujocoRobot) -> None:
    with pytest.raises(UnknownJointError, match="unknown joint 'left_wrist'; known: left_arm"):
        mujoco_robot.set_joint_positions({"left_wrist": 0.0})
    with pytest.raises(UnknownFrameError) as error:
        mujoco_robot.camera_pose("chest")
    assert str(error.value) == ("unknown camera 'chest'; known: head_left, head_right, "
                                "wrist_left, wrist_right")
    with pytest.raises(UnknownFrameError, match="unknown body or site 'hand'"):
        mujoco_robot.frame_pose("hand")
    with pytest.raises(UnknownFrameError, match="unknown keyframe 'rest'; known: home"):
        mujoco_robot.reset("rest")


def test_loading_errors(tmp_path: Path) -> None:
    with pytest.raises(RobotFileError, match=r"scene\.xml: missing"):
        MujocoRobot.from_file(tmp_path / "scene.xml")
    broken = tmp_path / "broken.xml"
    broken.write_text("<mujoco><worldbody><body></mujoco>")
    with pytest.raises(RobotFileError, match=r"broken\.xml: MuJoCo cannot load it"):
        MujocoRobot.from_file(broken)
