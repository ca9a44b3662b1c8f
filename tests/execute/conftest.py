"""Shared fixtures: the robot model and the shipped library, loaded once per session."""

import pytest

from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import load_library
from maniskill.library import SkillLibrary
from maniskill.robot import RobotModel, load_robot_model


@pytest.fixture(scope="session")
def robot_model() -> RobotModel:
    return load_robot_model()


@pytest.fixture(scope="session")
def library() -> SkillLibrary:
    return load_library(default_sources()).library
