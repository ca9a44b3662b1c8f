"""docs/artifacts.md: its example artifact is valid and is what msf fill writes."""

import re
from pathlib import Path

import yaml

from maniskill.artifacts.filled_skill import schema_errors
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.dsl.loader import load_library
from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.resources import data_dir

DOC = (Path(__file__).resolve().parents[2] / "docs/artifacts.md").read_text(encoding="utf-8")


def test_the_example_is_exactly_what_msf_fill_writes(tmp_path: Path) -> None:
    example = re.search(r"```yaml\n(.*?)```", DOC, re.S)
    assert example
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    result = fill(
        request_for_step(library, "Grasp", "black cup", meta="Pour"),
        library,
        OfflineAgent(),
        tmp_path,
    )
    # After a change to the library or the knowledge files: scripts/update_artifacts_doc.py
    assert result.path.read_text() == example.group(1)
    assert schema_errors(yaml.safe_load(example.group(1)), filled_skill_schema(library)) == []
    assert f"{result.path.name} (cache miss, 0 tokens)" in DOC
