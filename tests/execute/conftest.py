"""Shared fixtures: the robot model and the shipped library, loaded once per session; the
session's artifacts named for `cli_runs.traced_run`."""

from pathlib import Path

import pytest

from maniskill.robot import RobotModel, load_robot_model


@pytest.fixture(scope="session")
def robot_model() -> RobotModel:
    return load_robot_model()


@pytest.fixture(autouse=True)
def _cached_in(artifacts: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MSF_TEST_ARTIFACTS", str(artifacts))
