"""Inverse kinematics of one arm's tool-centre point: damped least squares on Pinocchio's
frame Jacobian (through `RobotModel`), over the arm's 6 joints with everything else (torso,
other arm, fingers) held where the seed configuration has it.

A solve aims at the target's centre and accepts a configuration within the waypoint's
position and orientation tolerance. A waypoint may leave the tool's turn about the vertical
(base_link z) free within a yaw tolerance: the target's rotation is turned about z, within
that band, to the one nearest the tool's, and while the turn is inside the band the solve
drops the Jacobian's z-rotation row (the arm may use that freedom to reach). Joints stay
inside the operating position limits (the hard limits less robot.yaml's
`operating_limits.position_margin`). The first start is the seed configuration (the previous
waypoint's solution, for continuity); when it fails, up to `restarts` random starts inside
the limits follow, drawn from a generator seeded with `seed`. A solution must be free of
self-collision (`RobotModel.self_collisions`).
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.trajectory_errors import IKFailed, IKStatus
from maniskill.read_only_array import read_only_array
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class IKOptions:
    """Solver settings: iterations per start, damping λ [1] of (J Jᵀ + λ² I), the largest
    joint step per iteration [rad], how many random restarts after the seed start, their
    RNG seed, when to stop refining (position [m], orientation [rad] residuals), and when to
    give a start up: its residual (position + 0.1 * orientation) fell by less than
    `stall_gain` over the last `stall_window` iterations."""

    max_iterations: int = 60
    damping: float = 0.02
    max_step: float = 0.3
    restarts: int = 8
    seed: int = 0
    converged_position: float = 1e-4
    converged_orientation: float = 1e-3
    check_self_collision: bool = True
    stall_window: int = 10
    stall_gain: float = 0.02


@dataclass(frozen=True, eq=False)
class IKSolution:
    """A configuration reaching the target: the full configuration `q` [rad or m] (the
    model's joint order), the residual position [m] and orientation [rad] errors, the
    iterations spent and which start found it (0 = the seed)."""

    q: Vector
    position_error: float
    orientation_error: float
    iterations: int
    start: int

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only_array(self.q))


def pose_error(current: Pose, target: Pose) -> Vector:
    """The 6-vector (position [m], rotation vector [rad]) from `current` to `target`, in
    base_link axes (the Jacobian's rows)."""
    error = np.empty(6)
    error[:3] = target.position - current.position
    error[3:] = RobotModel.rotation_log(target.rotation @ current.rotation.T)
    return error


class ArmIK:
    """The IK of one arm ("left" or "right") of `model`.

    Raises:
        ValueError: `arm` is not "left" or "right".
    """

    def __init__(self, model: RobotModel, arm: str, options: IKOptions | None = None) -> None:
        if arm not in ARM_SIDES:
            raise ValueError(f"unknown arm {arm!r}; known: {', '.join(ARM_SIDES)}")
        self.model = model
        self.arm = arm
        self.options = options or IKOptions()
        self.joint_names = model.group(f"{arm}_arm")
        self.indices = np.array(model.group_indices(f"{arm}_arm"))
        self.frame = model.spec.gripper(arm).tcp.name
        limits = [model.operating_position_limits(j) for j in self.joint_names]
        self.lower = np.array([low for low, _ in limits])
        self.upper = np.array([high for _, high in limits])

    def solve(
        self,
        target: Pose,
        position_tolerance: float,
        orientation_tolerance: float,
        seed_q: Vector,
        *,
        restarts: int | None = None,
        refine: bool = True,
        yaw_tolerance: float = 0.0,
    ) -> IKSolution:
        """A configuration whose tool-centre point is within `position_tolerance` [m] and
        `orientation_tolerance` [rad] of `target` (a pose in base_link), starting from the
        full configuration `seed_q` and then from up to `restarts` (default: the options')
        random starts. With `refine` the solve goes on, once within tolerance, down to
        the options' convergence residuals; without, it stops there (points along a line).
        `yaw_tolerance` [rad] frees the turn about base_link z within that band (see the
        module docstring); the orientation residual is measured from the turned target.

        Raises:
            IKFailed: no start converged within tolerance to a collision-free configuration;
                it carries the target, the best residual, the seed and the status.
        """
        options = self.options
        count = options.restarts if restarts is None else restarts
        rng = np.random.default_rng(options.seed)
        best: tuple[float, float] = (np.inf, np.inf)
        best_collisions: tuple[tuple[str, str], ...] = ()
        status = IKStatus.NOT_CONVERGED
        base = np.array(seed_q, dtype=float)
        for start in range(count + 1):
            q0 = base.copy()
            if start == 0:
                q0[self.indices] = np.clip(base[self.indices], self.lower, self.upper)
            else:
                q0[self.indices] = rng.uniform(self.lower, self.upper)
            q, iterations, error = self._descend(
                target, q0, position_tolerance, orientation_tolerance, refine, yaw_tolerance
            )
            residual = (float(np.linalg.norm(error[:3])), float(np.linalg.norm(error[3:])))
            within = residual[0] <= position_tolerance and residual[1] <= orientation_tolerance
            if not within:
                if status is IKStatus.NOT_CONVERGED and _better(residual, best):
                    best = residual
                continue
            collisions = (
                self.model.self_collisions(q, self.arm) if options.check_self_collision else ()
            )
            if collisions:
                status, best, best_collisions = IKStatus.SELF_COLLISION, residual, collisions
                continue
            return IKSolution(q, residual[0], residual[1], iterations, start)
        raise IKFailed(
            target,
            best,
            options.seed,
            status=status,
            arm=self.arm,
            attempts=count + 1,
            collisions=best_collisions,
        )

    def _descend(
        self,
        target: Pose,
        q: Vector,
        position_tolerance: float,
        orientation_tolerance: float,
        refine: bool = True,
        yaw_tolerance: float = 0.0,
    ) -> tuple[Vector, int, Vector]:
        options = self.options
        damping2 = options.damping**2
        stop_position, stop_orientation = position_tolerance, orientation_tolerance
        if refine:
            stop_position = min(options.converged_position, position_tolerance)
            stop_orientation = min(options.converged_orientation, orientation_tolerance)
        iterations = 0
        history: list[float] = []
        while True:
            pose, jacobian = self.model.frame_pose_and_jacobian(q, self.frame)
            goal, yaw_free = target, False
            if yaw_tolerance > 0.0:
                goal, yaw_free = yawed_toward(target, pose, yaw_tolerance)
            error = pose_error(pose, goal)
            if (
                np.linalg.norm(error[:3]) <= stop_position
                and np.linalg.norm(error[3:]) <= stop_orientation
            ) or iterations == options.max_iterations:
                break
            # A start that has stopped getting closer (a limit or out of reach) is given up.
            history.append(float(np.linalg.norm(error[:3]) + 0.1 * np.linalg.norm(error[3:])))
            window = options.stall_window
            if (
                len(history) > window
                and history[-1] > (1.0 - options.stall_gain) * history[-1 - window]
            ):
                break
            iterations += 1
            arm = jacobian[:, self.indices]
            task = error
            if yaw_free:  # the turn about z is inside its band: not a task row
                arm, task = arm[:5], error[:5]
            step = arm.T @ np.linalg.solve(arm @ arm.T + damping2 * np.eye(len(task)), task)
            largest = float(np.max(np.abs(step)))
            if largest > options.max_step:
                step *= options.max_step / largest
            q[self.indices] = np.clip(q[self.indices] + step, self.lower, self.upper)
        return q, iterations, error


def yawed_toward(target: Pose, current: Pose, tolerance: float) -> tuple[Pose, bool]:
    """`target` turned about base_link z by the angle, within ±`tolerance` [rad], that
    brings its rotation nearest `current`'s (the largest trace of R_z(ψ) R_target R_currentᵀ),
    and whether that angle is inside the band (not clipped)."""
    m = target.rotation @ current.rotation.T
    best = float(np.arctan2(m[0, 1] - m[1, 0], m[0, 0] + m[1, 1]))
    angle = float(np.clip(best, -tolerance, tolerance))
    c, s = np.cos(angle), np.sin(angle)
    turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    turned = Pose(target.frame, target.reference, target.position, turn @ target.rotation)
    return turned, abs(best) < tolerance


def _better(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] + 0.1 * a[1] < b[0] + 0.1 * b[1]
