"""The tasks of the evaluation suites: an instruction and the scene it runs in.

Read from `examples/instructions/paper_suites.yaml` (the paper's three suites).
"""

from dataclasses import dataclass
from pathlib import Path

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.exceptions import SuiteError
from maniskill.resources import data_dir


@dataclass(frozen=True)
class SuiteTask:
    """One task of a suite."""

    suite: str
    task: str
    scene: str
    instruction: str


def paper_suites_file() -> Path:
    """The shipped file of the paper's suites."""
    return data_dir("examples") / "instructions" / "paper_suites.yaml"


def load_suite_tasks(path: Path | None = None) -> tuple[SuiteTask, ...]:
    """Every task of every suite in `path` (default: the paper's), in file order.

    Raises:
        SuiteError: unreadable or not YAML (see `read_yaml`), a missing field, or a task
            named twice.
    """
    path = path or paper_suites_file()
    raw = read_yaml(path, lambda file, problem: SuiteError(f"{file}: {problem}"))
    if not isinstance(raw, dict) or not isinstance(raw.get("suites"), dict):
        raise SuiteError(f"{path}: expected a mapping 'suites: {{name: [tasks]}}'")
    tasks: list[SuiteTask] = []
    seen: set[tuple[str, str]] = set()
    for suite, entries in raw["suites"].items():
        for i, entry in enumerate(entries or []):
            where = f"{path}: suites.{suite}[{i}]"
            if not isinstance(entry, dict):
                raise SuiteError(f"{where}: expected a mapping with task, scene, instruction")
            missing = [k for k in ("task", "scene", "instruction") if not entry.get(k)]
            if missing:
                raise SuiteError(f"{where}: missing {', '.join(missing)}")
            key = (str(suite), str(entry["task"]))
            if key in seen:
                raise SuiteError(f"{where}: task {entry['task']!r} appears twice in {suite}")
            seen.add(key)
            tasks.append(
                SuiteTask(
                    str(suite), str(entry["task"]), str(entry["scene"]), str(entry["instruction"])
                )
            )
    return tuple(tasks)
