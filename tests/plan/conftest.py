"""Shared fixtures of the planner's tests: the shipped library and a planner over it."""

import pytest

from maniskill.library import SkillLibrary
from maniskill.plan.planner import Planner


@pytest.fixture(scope="session")
def planner(library: SkillLibrary) -> Planner:
    return Planner(library)
