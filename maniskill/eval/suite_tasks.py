"""The tasks of the evaluation suites: an instruction and the scene it runs in, and how
many trials each suite runs of them.

Read from `examples/instructions/paper_suites.yaml` (the paper's three suites).
"""

from dataclasses import dataclass
from pathlib import Path

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.exceptions import SuiteError
from maniskill.resources import data_dir


@dataclass(frozen=True)
class SuiteTask:
    """One task of a suite; `group` is the object group of an instance-transfer task."""

    suite: str
    task: str
    scene: str
    instruction: str
    group: str | None = None

    @property
    def unit(self) -> str:
        """What trials are counted per: the group where there is one, else the task."""
        return self.group or self.task


@dataclass(frozen=True)
class SuiteTrials:
    """How a suite is sampled: `count` trials per `per` (group or task)."""

    suite: str
    per: str
    count: int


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
            group = entry.get("group")
            tasks.append(
                SuiteTask(
                    str(suite), str(entry["task"]), str(entry["scene"]), str(entry["instruction"]),
                    None if group is None else str(group),
                )
            )
    return tuple(tasks)


def load_suite_trials(path: Path | None = None) -> dict[str, SuiteTrials]:
    """Each suite's trial counts in `path` (default: the paper's), by suite.

    Raises:
        SuiteError: unreadable, no `trials` mapping, a count that is not a positive
            integer, `per` other than group or task, or a suite without tasks.
    """
    path = path or paper_suites_file()
    raw = read_yaml(path, lambda file, problem: SuiteError(f"{file}: {problem}"))
    entries = raw.get("trials") if isinstance(raw, dict) else None
    if not isinstance(entries, dict):
        raise SuiteError(f"{path}: expected a mapping 'trials: {{suite: {{per, count}}}}'")
    suites = raw.get("suites") or {}
    out: dict[str, SuiteTrials] = {}
    for suite, entry in entries.items():
        where = f"{path}: trials.{suite}"
        if suite not in suites:
            raise SuiteError(f"{where}: no such suite; suites: {', '.join(suites)}")
        if not isinstance(entry, dict) or entry.get("per") not in ("group", "task"):
            raise SuiteError(f"{where}: expected {{per: group|task, count: N}}")
        count = entry.get("count")
        if not isinstance(count, int) or isinstance(count, bool) or count < 1:
            raise SuiteError(f"{where}: count must be a positive integer, not {count!r}")
        out[str(suite)] = SuiteTrials(str(suite), str(entry["per"]), count)
    return out
