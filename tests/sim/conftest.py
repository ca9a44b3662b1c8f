"""Shared fixtures: the robot in Pinocchio and in MuJoCo, loaded once per session."""

import pytest

from maniskill.robot import RobotModel, load_robot_model
from maniskill.sim import MujocoRobot


@pytest.fixture(scope="session")
def robot_model() -> RobotModel:
    return load_robot_model()


@pytest.fixture
def mujoco_robot() -> MujocoRobot:
    return MujocoRobot.load()
