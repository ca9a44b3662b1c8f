"""Shared fixtures of the compiler's tests: the shipped library and the robot model."""

import pytest

from maniskill.dsl.loader import load_library
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir
from maniskill.robot.robot_model import RobotModel, load_robot_model


@pytest.fixture(scope="session")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


@pytest.fixture(scope="session")
def model() -> RobotModel:
    return load_robot_model()
