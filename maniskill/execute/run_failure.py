"""How a run fails: at one step, in one stage, with the evidence of that stage."""

from enum import StrEnum

from maniskill.exceptions import ManiskillError


class Stage(StrEnum):
    """The stages of Algorithm 1 a step goes through, in order. `plan` and `fill` fail as
    bad input (exit 1: PlanError, FillError, an object the scene lacks); the others fail
    the task (exit 2)."""

    PLAN = "plan"
    FILL = "fill"
    GROUND = "ground"
    PRE = "pre"
    COMPILE = "compile"
    VALIDATE = "validate"
    EXECUTE = "execute"
    POST = "post"


class RunFailure(ManiskillError):
    """The task failed at `step` (its `skill`) in `stage`; `evidence` says why;
    `posture_bound`: only conditions that another torso posture may make true failed (a
    pre-condition of reach).

    Exit code 2: the input was valid, the robot could not do it.
    """

    exit_code = 2

    def __init__(self, step: int, skill: str, stage: Stage, evidence: str,
                 posture_bound: bool = False) -> None:
        self.step, self.skill, self.stage, self.evidence = step, skill, stage, evidence
        self.posture_bound = posture_bound
        super().__init__(f"step {step} ({skill}) failed at stage '{stage}': {evidence}")

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        return {"step": self.step, "skill": self.skill, "stage": str(self.stage),
                "evidence": self.evidence}
