"""Shared fixtures: the robot model and the shipped library, loaded once per session."""

import pytest

from maniskill.robot import RobotModel, load_robot_model


@pytest.fixture(scope="session")
def robot_model() -> RobotModel:
    return load_robot_model()
