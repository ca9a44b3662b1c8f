"""The shipped grounded programs (examples/grounded/) name artifacts that exist and load."""

from pathlib import Path

import pytest

from maniskill.compile.grounded_program_io import load_grounded_program
from maniskill.library import SkillLibrary

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples" / "grounded").glob("*.yaml"))


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_every_shipped_grounded_program_loads_with_its_artifacts(
        example: Path, library: SkillLibrary) -> None:
    steps, _, _ = load_grounded_program(example, library)
    assert steps and all(step.artifact_hash.startswith("sha256:") for step in steps)
