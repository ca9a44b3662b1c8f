"""The paper's own results on the real robot, as the suites file records them: its success
counts per suite, unit and method (Tables II-IV) and Task C's survival after each of its
steps (the survival figure).

Reports show them beside ours, labelled as the real robot's, and never merge the two.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.eval.eval_trial import METHODS
from maniskill.eval.suite_tasks import load_suite_tasks, load_suite_trials, paper_suites_file
from maniskill.exceptions import SuiteError

#: How many steps the paper's Task C survival figure has (its 11 Pick/Place/Pour steps).
TASK_C_PAPER_STEPS = 11
#: The suite whose trial count the survival counts are out of.
_SURVIVAL_SUITE = "long_horizon"


@dataclass(frozen=True)
class PaperResults:
    """The paper's real-robot results: `counts[suite][unit][method]` successes out of
    `trials[suite]` trials each; `survival[method][s]` of `trials["long_horizon"]` Task C
    trials still going after paper step s+1 (named `survival_steps[s]`)."""

    counts: Mapping[str, Mapping[str, Mapping[str, int]]]
    trials: Mapping[str, int]
    survival_steps: tuple[str, ...]
    survival: Mapping[str, tuple[int, ...]]

    def count(self, suite: str, unit: str, method: str) -> int | None:
        """The paper's successes for one cell (None: the paper has no such cell)."""
        return self.counts.get(suite, {}).get(unit, {}).get(method)


def load_paper_results(path: Path | None = None) -> PaperResults:
    """The `paper:` and `task_c_survival:` sections of `path` (default: the paper's suites
    file), with the trial counts of its `trials:` section.

    Raises:
        SuiteError: unreadable, a section missing or not a mapping, a suite without a trial
            count, a unit that is not one of its suite's, an unknown method, a count that is
            not an integer from 0 to the suite's trials, survival counts not one per step
            or rising from one step to the next (each names the file and the field).
    """
    path = path or paper_suites_file()
    raw = read_yaml(path, lambda file, problem: SuiteError(f"{file}: {problem}"))
    trials = {suite: entry.count for suite, entry in load_suite_trials(path).items()}
    units: dict[str, set[str]] = {}
    for task in load_suite_tasks(path):
        units.setdefault(task.suite, set()).add(task.unit)
    counts = _counts(path, raw.get("paper"), trials, units)
    steps, survival = _survival(path, raw.get("task_c_survival"), trials)
    return PaperResults(counts, trials, steps, survival)


def _counts(path: Path, section: Any, trials: Mapping[str, int],
            units: Mapping[str, set[str]]) -> dict[str, dict[str, dict[str, int]]]:
    if not isinstance(section, dict):
        raise SuiteError(f"{path}: expected a mapping "
                         "'paper: {suite: {unit: {method: count}}}'")
    out: dict[str, dict[str, dict[str, int]]] = {}
    for suite, entries in section.items():
        where = f"{path}: paper.{suite}"
        if suite not in trials:
            raise SuiteError(f"{where}: no trial count for this suite (trials.{suite}); "
                             f"suites counted: {', '.join(trials)}")
        if not isinstance(entries, dict):
            raise SuiteError(f"{where}: expected a mapping {{unit: {{method: count}}}}")
        out[str(suite)] = {}
        for unit, by_method in entries.items():
            if unit not in units.get(suite, set()):
                raise SuiteError(f"{where}.{unit}: no such unit in suites.{suite}; units: "
                                 f"{', '.join(sorted(units.get(suite, set())))}")
            if not isinstance(by_method, dict):
                raise SuiteError(f"{where}.{unit}: expected a mapping {{method: count}}")
            out[str(suite)][str(unit)] = {
                str(method): _count(f"{where}.{unit}.{method}", method, count, trials[suite])
                for method, count in by_method.items()
            }
    return out


def _survival(path: Path, section: Any,
              trials: Mapping[str, int]) -> tuple[tuple[str, ...], dict[str, tuple[int, ...]]]:
    where = f"{path}: task_c_survival"
    if not isinstance(section, dict):
        raise SuiteError(f"{where}: expected a mapping with steps and one list of counts "
                         "per method")
    if _SURVIVAL_SUITE not in trials:
        raise SuiteError(f"{where}: no trial count for {_SURVIVAL_SUITE} "
                         f"(trials.{_SURVIVAL_SUITE}) to count survival out of")
    steps = section.get("steps")
    if (not isinstance(steps, list) or len(steps) != TASK_C_PAPER_STEPS
            or not all(isinstance(s, str) and s for s in steps)):
        raise SuiteError(f"{where}.steps: expected a list of the paper's "
                         f"{TASK_C_PAPER_STEPS} step names, not {steps!r}")
    survival: dict[str, tuple[int, ...]] = {}
    for method, counts in section.items():
        if method == "steps":
            continue
        field = f"{where}.{method}"
        if method not in METHODS:
            raise SuiteError(f"{field}: unknown method {method!r}; one of {', '.join(METHODS)}")
        if not isinstance(counts, list) or len(counts) != len(steps):
            raise SuiteError(f"{field}: expected {len(steps)} counts (one per step), "
                             f"not {counts!r}")
        values = tuple(_count(f"{field}[{i}]", method, c, trials[_SURVIVAL_SUITE])
                       for i, c in enumerate(counts))
        for i in range(1, len(values)):
            if values[i] > values[i - 1]:
                raise SuiteError(f"{field}[{i}]: survival rises from {values[i - 1]} to "
                                 f"{values[i]} at step {i + 1}; a trial that stopped does "
                                 "not go on")
        survival[str(method)] = values
    return tuple(steps), survival


def _count(field: str, method: object, count: object, trials: int) -> int:
    if method not in METHODS:
        raise SuiteError(f"{field}: unknown method {method!r}; one of {', '.join(METHODS)}")
    if not isinstance(count, int) or isinstance(count, bool) or not 0 <= count <= trials:
        raise SuiteError(f"{field}: expected a count of 0 to {trials} trials, not {count!r}")
    return count
