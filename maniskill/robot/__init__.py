"""The robot model: facts, robot.yaml, generated descriptions, and forward kinematics.

`robot_model` is the only module of the project that imports Pinocchio.
"""

from maniskill.robot.camera_convention import flip_optical_mujoco
from maniskill.robot.camera_spec import CameraSpec
from maniskill.robot.control_spec import ControlSpec, FingerDrive, JointGains
from maniskill.robot.errors import (
    ConfigurationError,
    RobotFileError,
    TrajectoryError,
    UnknownFrameError,
    UnknownGroupError,
    UnknownJointError,
)
from maniskill.robot.facts import JointFact, RobotFacts, load_facts
from maniskill.robot.frame_offset import FrameOffset
from maniskill.robot.gripper_spec import GripperSpec
from maniskill.robot.joint_trajectory import JointTrajectory
from maniskill.robot.operating_limits import GroupRate, HardLimits, OperatingLimits
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model
from maniskill.robot.robot_spec import RobotSpec, Workspace, default_robot_dir, load_robot_spec

__all__ = [
    "CameraSpec",
    "ConfigurationError",
    "ControlSpec",
    "FingerDrive",
    "FrameOffset",
    "GripperSpec",
    "GroupRate",
    "HardLimits",
    "JointFact",
    "JointGains",
    "JointTrajectory",
    "OperatingLimits",
    "Pose",
    "RobotFacts",
    "RobotFileError",
    "RobotModel",
    "RobotSpec",
    "TrajectoryError",
    "UnknownFrameError",
    "UnknownGroupError",
    "UnknownJointError",
    "Workspace",
    "default_robot_dir",
    "flip_optical_mujoco",
    "load_facts",
    "load_robot_model",
    "load_robot_spec",
]
