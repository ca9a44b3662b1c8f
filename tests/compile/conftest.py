"""Shared fixtures of the compiler's tests: the shipped library and the robot model."""

import pytest

from maniskill.robot.robot_model import RobotModel, load_robot_model


@pytest.fixture(scope="session")
def model() -> RobotModel:
    return load_robot_model()
