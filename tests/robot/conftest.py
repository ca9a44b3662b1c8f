"""Shared fixtures: the shipped robot, loaded once per test session."""

import shutil
from pathlib import Path

import pytest

from maniskill.robot import RobotModel, RobotSpec, default_robot_dir, load_robot_model
from maniskill.robot.robot_spec import load_robot_spec


@pytest.fixture(scope="session")
def robot_model() -> RobotModel:
    return load_robot_model()


@pytest.fixture(scope="session")
def robot_spec() -> RobotSpec:
    return load_robot_spec()


@pytest.fixture
def robot_copy(tmp_path: Path) -> Path:
    """A writable copy of robots/r1lite/ to break on purpose."""
    target = tmp_path / "r1lite"
    shutil.copytree(default_robot_dir(), target)
    return target
