"""The trials of an evaluation: which task, instance, method, grounder and seed each one is.

Trial k of a unit (an object group, or a task) uses layout seed `first_seed + k` for every
method, so methods are compared on the same layouts and anyone can check results on seeds
nobody tuned on. A group's trials take its instances in turn (trial k: instance k mod n).
"""

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from maniskill.eval.suite_tasks import SuiteTask, SuiteTrials
from maniskill.exceptions import SuiteError

#: The methods `msf eval --method` runs: the run's fill ablation and whether the grounder is
#: shown the contract (a1: label names and their count only).
METHODS: Mapping[str, str] = {
    "full": "joint generation, contract-guided grounding (the paper's method)",
    "a1": "no contract: the grounder gets only the keypoint labels and their number",
    "a2": "independent generation: each step filled without its meta-skill context",
}
#: The grounders and depth-noise models `msf eval` offers.
EVAL_GROUNDERS = ("oracle",)
NOISES = ("none",)


@dataclass(frozen=True)
class Trial:
    """One trial: `unit` is the object group (instance transfer) or the task it counts
    toward, `index` its number k within the unit, `task` the suite task it runs."""

    suite: str
    unit: str
    index: int
    method: str
    grounder: str
    noise: str
    seed: int
    task: str
    scene: str
    instruction: str

    @property
    def key(self) -> tuple[str, str, int, str, str, str]:
        """What identifies it in a results database."""
        return (self.suite, self.unit, self.index, self.method, self.grounder, self.noise)

    @property
    def label(self) -> str:
        """How progress and errors name it."""
        return f"{self.suite}/{self.unit}#{self.index} {self.method}"


def _choose(kind: str, given: Sequence[str], valid: Sequence[str]) -> None:
    unknown = [g for g in given if g not in valid]
    if unknown:
        raise SuiteError(f"unknown {kind} {', '.join(map(repr, unknown))}; "
                         f"choose from {', '.join(valid)}")


def plan_trials(tasks: Sequence[SuiteTask], counts: Mapping[str, SuiteTrials],
                suites: Sequence[str], methods: Sequence[str], grounder: str = "oracle",
                noise: str = "none", trials: int | None = None,
                first_seed: int = 0) -> tuple[Trial, ...]:
    """Every trial of `suites` for `methods`, in suite, unit, trial, method order; `trials`
    replaces each suite's count (None: the file's).

    Raises:
        SuiteError: an unknown suite, method, grounder or noise; trials or first_seed out
            of range; a suite without a trial count.
    """
    known = list(dict.fromkeys(t.suite for t in tasks))
    _choose("suite", suites, known)
    _choose("method", methods, list(METHODS))
    _choose("grounder", [grounder], EVAL_GROUNDERS)
    _choose("noise", [noise], NOISES)
    if trials is not None and trials < 1:
        raise SuiteError(f"--trials must be at least 1, not {trials}")
    if first_seed < 0:
        raise SuiteError(f"--first-seed must be at least 0, not {first_seed}")
    out: list[Trial] = []
    for suite in suites:
        if suite not in counts:
            raise SuiteError(f"suite {suite!r} has no trial count (trials.{suite})")
        count = trials if trials is not None else counts[suite].count
        units: dict[str, list[SuiteTask]] = {}
        for task in (t for t in tasks if t.suite == suite):
            units.setdefault(task.unit if counts[suite].per == "group" else task.task,
                             []).append(task)
        for unit, members in units.items():
            for k in range(count):
                task = members[k % len(members)]
                out.extend(Trial(suite, unit, k, method, grounder, noise, first_seed + k,
                                 task.task, task.scene, task.instruction)
                           for method in methods)
    return tuple(out)
