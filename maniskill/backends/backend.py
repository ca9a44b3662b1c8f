"""What every backend is: it measures the robot and executes one compiled step at a time.

`execute(step, contact_width)` plays the step's arm samples at the control rate and its
gripper events at their times, and returns what was measured. A step whose tracking error
passes `TRACKING_TOLERANCE` (a blocked arm), or whose fingers stop at a width unlike the
grasp's contact width, is aborted with `ExecutionFailed` and its evidence.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.program_compiler import CompiledStep
from maniskill.exceptions import ManiskillError
from maniskill.perception.observation import Observation

Vector = NDArray[np.float64]

#: The backends `msf run --backend` offers.
BACKENDS = ("mujoco",)
#: An arm joint this far [rad] behind its setpoint is blocked.
TRACKING_TOLERANCE = 0.08
#: Fingers pressing on the table harder than this [N] stop the arm: a fingertip grasp of a
#: flat object may touch the table, not push into it (the pads close with 20 N).
TABLE_FORCE_LIMIT = 15.0
#: Fingers that stop more than this [m] wider than the contact width are blocked; below
#: `SHUT` [m] they closed on nothing.
STALL_TOLERANCE = 0.012
SHUT = 0.002


class ExecutionFailed(ManiskillError):
    """A step the robot could not play through. Exit code 2 (the task failed at `step`)."""

    exit_code = 2

    def __init__(self, step: int, why: str, time: float) -> None:
        self.step, self.why, self.time = step, why, time
        super().__init__(f"step {step}: {why} (t = {time:.2f} s into the step)")


@dataclass(frozen=True, eq=False)
class StepExecution:
    """What one step measured: its simulated `duration` [s] and wall time [s], the largest
    arm tracking error [rad], the final gripper openings [m] and finger efforts [N] per arm,
    the acting arm's fingertip positions (N x 3) [m], one per control period, and the largest
    force [N] its fingers pressed on the table with."""

    duration: float
    wall: float
    tracking_error: float
    openings: Mapping[str, float]
    efforts: Mapping[str, float]
    fingertip_path: Vector = field(repr=False)
    table_force: float = 0.0

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        return {
            "duration_s": round(self.duration, 4),
            "wall_s": round(self.wall, 4),
            "tracking_error_rad": round(self.tracking_error, 5),
            "openings_m": {a: round(v, 5) for a, v in self.openings.items()},
            "efforts_n": {a: round(v, 3) for a, v in self.efforts.items()},
            "table_force_n": round(self.table_force, 3),
        }


class Backend(Protocol):
    """A robot the runtime drives (see the module docstring)."""

    @property
    def name(self) -> str:
        """Its name, as `--backend` takes it."""
        ...

    @property
    def time(self) -> float:
        """The robot's clock [s] since the run began."""
        ...

    def joint_positions(self) -> Vector:
        """The measured configuration [rad or m] in the robot model's joint order."""
        ...

    def gripper_openings(self) -> dict[str, float]:
        """The measured opening [m] of each arm's gripper."""
        ...

    def finger_efforts(self) -> dict[str, float]:
        """The mean finger force magnitude [N] of each arm's gripper."""
        ...

    def observe(self) -> Observation | None:
        """The latest calibrated views (None where the grounder reads its own source)."""
        ...

    def execute(self, step: CompiledStep, contact_width: float | None) -> StepExecution:
        """Plays `step`; `contact_width` [m] is the grasp's, for the fingers' check.

        Raises:
            ExecutionFailed: the arm is blocked or the fingers stall.
        """
        ...

    def settle(self, seconds: float) -> None:
        """Lets the robot hold still for `seconds` [s]."""
        ...

    def close(self) -> None:
        """Releases what it opened (a video file, a viewer)."""
        ...
