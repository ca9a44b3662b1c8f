"""Fills every atomic step of the paper's suites into skills/filled/ (offline agent).

Both generation modes are filled: joint (the method) and independent (ablation
a2); ablation a1 changes only perception and reuses the joint artifacts.

    .venv/bin/python scripts/fill_paper_artifacts.py           # write skills/filled/
    .venv/bin/python scripts/fill_paper_artifacts.py --check   # exit 1 if out of date
"""

import argparse
import sys
import tempfile
from pathlib import Path

from maniskill.artifacts.ablations import FILLED_ABLATIONS
from maniskill.dsl.loader import load_library
from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.fill.program_filler import fill_program
from maniskill.plan.planner import Planner
from maniskill.resources import data_dir

ROOT = Path(__file__).resolve().parents[1]
FILLED = ROOT / "skills" / "filled"


def fill_all(root: Path) -> set[Path]:
    """Fills every step of every task into `root`; returns the files, relative to it."""
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    planner = Planner(library)
    agent = OfflineAgent()
    files: set[Path] = set()
    for task in load_suite_tasks():
        program = planner.plan(task.instruction)
        for ablation in FILLED_ABLATIONS:
            for result in fill_program(program, library, agent, root, ablation):
                files.add(result.path.relative_to(root))
    return files


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if stale")
    args = parser.parse_args()
    if not args.check:
        for stale in FILLED.rglob("*.yaml") if FILLED.exists() else []:
            stale.unlink()
        files = fill_all(FILLED)
        print(f"filled {len(files)} artifacts into {FILLED}")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        fresh = Path(tmp)
        files = fill_all(fresh)
        shipped = (
            {p.relative_to(FILLED) for p in FILLED.rglob("*.yaml")} if FILLED.exists() else set()
        )
        problems = sorted(str(p) for p in files ^ shipped)
        problems += sorted(
            str(p) for p in files & shipped if (fresh / p).read_bytes() != (FILLED / p).read_bytes()
        )
    if problems:
        print(
            "skills/filled/ is out of date; run scripts/fill_paper_artifacts.py:",
            *problems,
            sep="\n  ",
        )
        return 1
    print(f"skills/filled/ is up to date ({len(files)} artifacts)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
