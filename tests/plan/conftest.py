"""Shared fixtures of the planner's tests: the shipped library and a planner over it."""

import pytest

from maniskill.dsl.loader import load_library
from maniskill.library import SkillLibrary
from maniskill.plan.planner import Planner
from maniskill.resources import data_dir


@pytest.fixture(scope="session")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


@pytest.fixture(scope="session")
def planner(library: SkillLibrary) -> Planner:
    return Planner(library)
