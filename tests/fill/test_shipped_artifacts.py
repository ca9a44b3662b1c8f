"""skills/filled/: the offline agent's artifacts for every step of the paper's suites."""

import subprocess
import sys
from pathlib import Path

from maniskill.artifacts.filled_skill import load_filled
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.dsl.loader import load_library
from maniskill.resources import data_dir

ROOT = Path(__file__).resolve().parents[2]
FILLED = ROOT / "skills" / "filled"


def test_shipped_artifacts_are_up_to_date() -> None:
    result = subprocess.run(
        [sys.executable, "scripts/fill_paper_artifacts.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.startswith("skills/filled/ is up to date (")


def test_every_shipped_artifact_is_valid() -> None:
    schema = filled_skill_schema(load_library([data_dir("skills"), data_dir("contracts")]).library)
    documents = [load_filled(path, schema) for path in sorted(FILLED.rglob("*.yaml"))]
    assert len(documents) >= 250
    ablations = {d["metadata"]["ablation"] for d in documents}
    assert ablations == {"none", "a2"}


def test_the_pour_in_task_c_leans_its_rim_pinch_only_with_context() -> None:
    schema = filled_skill_schema(load_library([data_dir("skills"), data_dir("contracts")]).library)
    grasps = [load_filled(p, schema) for p in sorted((FILLED / "Grasp").glob("cup--*.yaml"))]
    in_pour = {
        d["metadata"]["ablation"]: d["spec"]["contract"]["normal"]["constraint"]
        for d in grasps
        if d["metadata"]["context"]["meta"] == "Pour"
    }
    assert in_pour == {"none": "range", "a2": "upright"}
