"""Test-session setup shared by every test folder."""

import os
import shutil
from pathlib import Path

import pytest

from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import load_library
from maniskill.library import SkillLibrary

# MuJoCo offscreen rendering needs a GL backend; EGL works with Mesa on CPU-only machines.
os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def artifacts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of the shipped artifacts, so that runs filling new pairs leave skills/ alone."""
    root = Path(__file__).resolve().parents[1] / "skills" / "filled"
    copy = tmp_path_factory.mktemp("artifacts") / "filled"
    shutil.copytree(root, copy)
    return copy


@pytest.fixture(scope="session")
def library() -> SkillLibrary:
    """The shipped skill library (skills/ and contracts/)."""
    return load_library(default_sources()).library
