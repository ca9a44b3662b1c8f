"""What one trial gave: the world's verdict, the run's own belief, where it stopped, how far
it got (atomic steps and calls), and what it cost (simulated and wall time, tokens).

A trial stops at one stage: a run's failure stage (plan, fill, ground, pre, compile,
validate, execute, post), `timeout` or `crash` (the runner's; `step`, `skill` and
`evidence` then say the last stage reached), or `done` when every step's conditions held
(the world may still say no: `believed and not succeeded`).
"""

from dataclasses import asdict, dataclass, fields
from typing import Any

from maniskill.eval.eval_trial import Trial

#: Where a trial can stop, in the order of Algorithm 1, then the runner's own.
TRIAL_STAGES = ("plan", "fill", "ground", "pre", "compile", "validate", "execute", "post",
                "done", "timeout", "crash")
#: Fields that depend on the machine, not on the seeds (left out when runs are compared).
MACHINE_FIELDS = ("wall_s",)


@dataclass(frozen=True)
class TrialResult(Trial):
    """One finished trial: the trial (its fields first, so that a row reads as the trial
    and its outcome), then its outcome (see the module docstring); `step_calls[i]` is the
    call atomic step i belongs to, so that calls completed can be read from steps
    completed."""

    succeeded: bool
    believed: bool
    stage: str
    step: int | None
    skill: str | None
    evidence: str
    steps_completed: int
    step_calls: tuple[int, ...]
    calls_total: int
    world: str | None
    tokens: int
    simulated_s: float
    wall_s: float

    def __post_init__(self) -> None:
        if self.stage not in TRIAL_STAGES:
            raise ValueError(f"unknown trial stage {self.stage!r}; one of "
                             f"{', '.join(TRIAL_STAGES)}")

    @property
    def calls_completed(self) -> int:
        """Calls whose every atomic step completed."""
        done = self.step_calls[:self.steps_completed]
        remaining = set(self.step_calls[self.steps_completed:])
        return len({c for c in done if c not in remaining})

    @property
    def believed_but_failed(self) -> bool:
        """The run believed it succeeded; the world says no."""
        return self.believed and not self.succeeded

    def as_dict(self) -> dict[str, Any]:
        """Its JSON form (one line of `msf eval export`)."""
        out = asdict(self)
        out["step_calls"] = list(self.step_calls)
        return out

    @classmethod
    def from_dict(cls, raw: dict[str, Any]) -> "TrialResult":
        """The inverse of `as_dict` (a database row or an exported line)."""
        values = {f.name: raw[f.name] for f in fields(cls)}
        values["step_calls"] = tuple(values["step_calls"])
        values["succeeded"], values["believed"] = bool(raw["succeeded"]), bool(raw["believed"])
        return cls(**values)

    @classmethod
    def stopped(cls, trial: Trial, stage: str, evidence: str, step: int | None = None,
                skill: str | None = None, wall_s: float = 0.0) -> "TrialResult":
        """A trial that ended before a run report: at plan or fill (bad input the planner
        or agent refused), or by the runner (timeout, crash)."""
        return cls(**_identity(trial), succeeded=False, believed=False, stage=stage,
                   step=step, skill=skill, evidence=evidence, steps_completed=0,
                   step_calls=(), calls_total=0, world=None, tokens=0, simulated_s=0.0,
                   wall_s=round(wall_s, 3))


def _identity(trial: Trial) -> dict[str, Any]:
    """The trial's own fields (a TrialResult given as a trial keeps only these)."""
    return {f.name: getattr(trial, f.name) for f in fields(Trial)}


def result_of_run(trial: Trial, report: Any) -> TrialResult:
    """The result of a finished `msf run` (a `RunReport`)."""
    outcome, failure = report.outcome, report.failure
    step_calls = tuple(a.call for a in outcome.program.atomic)
    completed = len(step_calls) if failure is None else failure.step
    # Tokens this trial spent: only artifacts filled now (a cached one cost nothing here).
    tokens = sum(int(v) for s in outcome.steps if s.artifact.get("cache") == "miss"
                 for v in dict(s.artifact.get("tokens") or {}).values())
    return TrialResult(
        **_identity(trial), succeeded=bool(report.succeeded), believed=bool(report.believed),
        stage="done" if failure is None else str(failure.stage),
        step=None if failure is None else failure.step,
        skill=None if failure is None else failure.skill,
        evidence="" if failure is None else failure.evidence,
        steps_completed=completed, step_calls=step_calls,
        calls_total=len(outcome.program.calls),
        world=None if report.world is None else str(report.world), tokens=tokens,
        simulated_s=round(float(report.simulated_s), 3), wall_s=round(float(report.wall_s), 3))
