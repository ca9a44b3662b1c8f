"""What every grounder is: `ground(request, observation, state) -> Grounding`.

A grounder gets its source in its constructor (the simulated world for `oracle`, the
cameras for perception) and turns one atomic step's filled contract into a `GroundedStep`
from the latest observation: the objects' points and dimensions, the contract's keypoints
and normals. All grounders hand their clouds to the same keypoint placement, so they differ
in sensing only. Every result names the grounder that made it.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from maniskill.compile.grounded_step import GroundedStep
from maniskill.exceptions import ManiskillError
from maniskill.perception.observation import Observation
from maniskill.plan.program import AtomicStep

if TYPE_CHECKING:
    from maniskill.execute.execution_state import ExecutionState

#: The grounders `msf run --grounder` offers.
GROUNDERS = ("oracle",)


class GroundingFailed(ManiskillError):
    """A step whose objects or keypoints cannot be grounded. Exit code 2: the input was
    valid, the robot could not see what the step needs (`step`, `what`, `why`)."""

    exit_code = 2

    def __init__(self, step: int, what: str, why: str) -> None:
        self.step, self.what, self.why = step, what, why
        super().__init__(f"step {step}: cannot ground {what}: {why}")


@dataclass(frozen=True)
class GroundingRequest:
    """One atomic step to ground: its place `index` in the program, the planner's step,
    its FilledSkill `artifact` and the scene ids its roles resolved to; `withhold_contract`
    is ablation A1 (no contract: see `contract_shown`)."""

    index: int
    atomic: AtomicStep
    artifact: Mapping[str, Any]
    held: str | None
    target: str | None
    withhold_contract: bool = False

    def contract_shown(self) -> dict[str, Any]:
        """The contract the grounder may read. Under A1 the descriptions and the normal
        constraint are withheld: it gets the keypoint labels (with the role whose object
        each lies on) and so their number, nothing else."""
        contract = dict(self.artifact["spec"]["contract"])
        if not self.withhold_contract:
            return contract
        return {"keypoints": {label: {"role": entry["role"]}
                              for label, entry in contract["keypoints"].items()},
                "normal": {"constraint": "none"}}


@dataclass(frozen=True)
class Grounding:
    """A grounded step, the `grounder` that made it, and notes for the trace."""

    step: GroundedStep
    grounder: str
    notes: tuple[str, ...] = ()


class Grounder(Protocol):
    """Grounds steps from observations (see the module docstring)."""

    @property
    def name(self) -> str:
        """Its name, as `--grounder` takes it and every report shows it."""
        ...

    def ground(self, request: GroundingRequest, observation: Observation | None,
               state: "ExecutionState") -> Grounding:
        """The grounded step.

        Raises:
            GroundingFailed: an object is not seen, or a keypoint cannot be placed.
        """
        ...
