"""Shared fixtures: the robot model and the shipped library, loaded once per session."""

import shutil
from pathlib import Path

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


@pytest.fixture(scope="session")
def artifacts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of the shipped artifacts, so that runs filling new pairs leave skills/ alone."""
    root = Path(__file__).resolve().parents[2] / "skills" / "filled"
    copy = tmp_path_factory.mktemp("artifacts") / "filled"
    shutil.copytree(root, copy)
    return copy
