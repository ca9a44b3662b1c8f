"""The errors of the trajectory stages (IK, joint path, timing, safety), each with its evidence.

Every one is a `CompileError`; each builds its own message from what it keeps, and keeps a
status enum saying which way the stage failed (after toppra's return codes).
"""

from enum import Enum

import numpy as np

from maniskill.exceptions import CompileError
from maniskill.robot.pose import Pose


class IKStatus(Enum):
    """Why an IK solve ended without a solution."""

    NOT_CONVERGED = "not_converged"  # the best residual stayed outside the tolerance
    SELF_COLLISION = "self_collision"  # every configuration within tolerance collides
    DISCONTINUOUS = "discontinuous"  # a linear stage's next solution jumped in joint space


class IKFailed(CompileError):
    """No configuration of the arm reaches `target` within its tolerances.

    `residual` is the best (position [m], orientation [rad]) error found, `seed` the
    random seed of the restarts, `status` why, `arm` the arm, `attempts` how many starts
    were tried, and `collisions` the touching link pairs of the best solution (if any).
    """

    def __init__(
        self,
        target: Pose,
        residual: tuple[float, float],
        seed: int,
        *,
        status: IKStatus = IKStatus.NOT_CONVERGED,
        arm: str = "",
        attempts: int = 1,
        collisions: tuple[tuple[str, str], ...] = (),
    ) -> None:
        self.target = target
        self.residual = residual
        self.seed = seed
        self.status = status
        self.arm = arm
        self.attempts = attempts
        self.collisions = collisions
        x, y, z = (float(v) for v in np.asarray(target.position))
        detail = ""
        if collisions:
            detail = "; touching: " + ", ".join(f"{a}/{b}" for a, b in collisions)
        super().__init__(
            f"IK failed ({status.value}) for the {arm or '?'} arm at {target.frame} "
            f"({x:.4f}, {y:.4f}, {z:.4f}) m in {target.reference}: best residual "
            f"{residual[0] * 1000:.2f} mm, {np.degrees(residual[1]):.2f} deg after "
            f"{attempts} start(s) (seed {seed}){detail}"
        )


class JointPathError(CompileError):
    """A Cartesian plan that gives no joint path (no waypoints, an unknown arm or motion)."""

    def __init__(self, step: int, problem: str) -> None:
        self.step = step
        self.problem = problem
        super().__init__(f"step {step}: {problem}")


class TimingStatus(Enum):
    """How time parametrisation failed."""

    INFEASIBLE = "infeasible"  # toppra found no parametrisation
    LIMITS_EXCEEDED = "limits_exceeded"  # the samples broke a limit even after tightening


class TimingFailed(CompileError):
    """A joint path segment that could not be timed within the limits."""

    def __init__(self, segment: int, status: TimingStatus, detail: str) -> None:
        self.segment = segment
        self.status = status
        self.detail = detail
        super().__init__(f"timing failed ({status.value}) on segment {segment}: {detail}")


class SafetyCheck(Enum):
    """The validator's checks, in the order it runs them."""

    CONTINUITY = "continuity"
    JOINT_LIMITS = "joint_limits"
    VELOCITY = "velocity"
    ACCELERATION = "acceleration"
    WORKSPACE = "workspace"
    SELF_COLLISION = "self_collision"


_UNITS = {
    SafetyCheck.CONTINUITY: "rad",
    SafetyCheck.JOINT_LIMITS: "rad",
    SafetyCheck.VELOCITY: "rad/s",
    SafetyCheck.ACCELERATION: "rad/s^2",
    SafetyCheck.WORKSPACE: "m",
    SafetyCheck.SELF_COLLISION: "m",
}


class UnsafeTrajectory(CompileError):
    """A trajectory the safety validator refuses: which `check`, which `joint` (or frame, or
    link pair), at what `time` [s], the `value` found and the `limit` it broke (units of
    the check: rad or m, rad/s or m/s, rad/s² or m/s², m)."""

    exit_code = 2

    def __init__(
        self,
        check: SafetyCheck,
        joint: str,
        time: float,
        value: float,
        limit: float,
        detail: str = "",
    ) -> None:
        self.check = check
        self.joint = joint
        self.time = time
        self.value = value
        self.limit = limit
        self.detail = detail
        unit = _UNITS[check]
        extra = f" ({detail})" if detail else ""
        super().__init__(
            f"unsafe trajectory: {check.value} check failed for {joint} at "
            f"t = {time:.3f} s: {value:.4g} {unit}, limit {limit:.4g} {unit}"
            f"{extra}"
        )
