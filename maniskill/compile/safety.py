"""The safety validator: every trajectory passes it before any backend may receive it.

Checks, in order (the first failure raises, naming the check, the joint or frame or link
pair, the time and the value against its limit):

1. continuity: the first sample equals the robot's current configuration within
   `continuity_tolerance` [rad], and starts at rest (|q̇| ≤ `rest_tolerance` [rad/s]);
2. joint limits: every sample inside the hard position limits (the URDF's), and finite;
3. velocity, 4. acceleration: every sample within robot.yaml's operating limits (its own
   speed scale applied; a trajectory timed slower passes with room), within a relative
   `rate_tolerance`;
5. workspace: both tool-centre points inside robot.yaml's `workspace.tcp_box`, at samples
   no more than `workspace_step` [rad] of joint travel apart (and the first and last);
6. self-collision: `RobotModel.self_collisions` at samples no more than `collision_step`
   [rad] of joint travel apart (and the first and last).

Joints the trajectory does not move stay at the current configuration.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.trajectory import Trajectory
from maniskill.compile.trajectory_errors import SafetyCheck, UnsafeTrajectory
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class SafetyOptions:
    """Tolerances of the checks: start position [rad], start velocity [rad/s], relative
    excess allowed on the velocity and acceleration limits [1], and the joint travel [rad]
    between workspace and self-collision samples."""

    continuity_tolerance: float = 1e-3
    rest_tolerance: float = 1e-6
    rate_tolerance: float = 1e-6
    workspace_step: float = 0.02
    collision_step: float = 0.05


@dataclass(frozen=True)
class SafetyReport:
    """What passed: the checks run, the samples checked, and how many of them were
    checked for workspace and self-collision."""

    checks: tuple[SafetyCheck, ...]
    samples: int
    workspace_samples: int
    collision_samples: int


def sparse_samples(positions: Vector, step: float) -> NDArray[np.intp]:
    """Indices of samples no more than `step` [rad] of largest-joint travel apart, the
    first and last included."""
    if len(positions) <= 2:
        return np.arange(len(positions))
    travel = np.concatenate([[0.0], np.cumsum(np.max(np.abs(np.diff(positions, axis=0)), axis=1))])
    bins = np.floor(travel / step)
    picked = np.flatnonzero(np.diff(bins) > 0) + 1
    return np.unique(np.concatenate([[0], picked, picked - 1, [len(positions) - 1]]))


def validate_trajectory(
    model: RobotModel, trajectory: Trajectory, current: Vector, options: SafetyOptions | None = None
) -> SafetyReport:
    """Checks `trajectory` against the robot's limits, workspace and itself, starting
    from the full configuration `current` [rad or m].

    Raises:
        UnsafeTrajectory: the first check that fails, with the joint (frame, link pair),
            the time [s], the value and the limit.
        UnknownJointError: the trajectory names a joint the model does not have.
    """
    opts = options or SafetyOptions()
    names = trajectory.joint_names
    indices = [model.index(j) for j in names]
    times, positions = trajectory.times, trajectory.positions
    start = model.configuration(current)

    gap = np.abs(positions[0] - start[indices])
    if gap.max() > opts.continuity_tolerance:
        j = int(np.argmax(gap))
        raise UnsafeTrajectory(
            SafetyCheck.CONTINUITY,
            names[j],
            float(times[0]),
            float(positions[0, j]),
            float(start[indices[j]]),
            f"the current position is {start[indices[j]]:.4g}, "
            f"tolerance {opts.continuity_tolerance:g}",
        )
    moving = np.abs(trajectory.velocities[0])
    if moving.max() > opts.rest_tolerance:
        j = int(np.argmax(moving))
        raise UnsafeTrajectory(
            SafetyCheck.CONTINUITY,
            names[j],
            float(times[0]),
            float(trajectory.velocities[0, j]),
            opts.rest_tolerance,
            "the first sample is not at rest",
        )

    lower, upper = model.lower[indices], model.upper[indices]
    for array in (positions, trajectory.velocities, trajectory.accelerations):
        bad = ~np.isfinite(array)
        if bad.any():
            k, j = (int(v) for v in np.argwhere(bad)[0])
            raise UnsafeTrajectory(
                SafetyCheck.JOINT_LIMITS,
                names[j],
                float(times[k]),
                float(array[k, j]),
                float(upper[j]),
                "not finite",
            )
    excess = np.maximum(lower - positions, positions - upper)
    if excess.max() > 0.0:
        k, j = (int(v) for v in np.unravel_index(np.argmax(excess), excess.shape))
        bound = lower[j] if positions[k, j] < lower[j] else upper[j]
        raise UnsafeTrajectory(
            SafetyCheck.JOINT_LIMITS,
            names[j],
            float(times[k]),
            float(positions[k, j]),
            float(bound),
        )

    for check, values, limit in (
        (
            SafetyCheck.VELOCITY,
            trajectory.velocities,
            np.array([model.operating_velocity(j) for j in names]),
        ),
        (
            SafetyCheck.ACCELERATION,
            trajectory.accelerations,
            np.array([model.operating_acceleration(j) for j in names]),
        ),
    ):
        ratio = np.abs(values) / limit
        if ratio.max() > 1.0 + opts.rate_tolerance:
            k, j = (int(v) for v in np.unravel_index(np.argmax(ratio), ratio.shape))
            raise UnsafeTrajectory(
                check, names[j], float(times[k]), float(values[k, j]), float(limit[j])
            )

    lower_box, upper_box = (np.array(v) for v in model.spec.workspace.tcp_box)
    sides = tuple(model.spec.grippers)
    # A tool whose arm the trajectory does not move stays where it starts: checked once.
    moved = set(indices)
    moving = tuple(s for s in sides if moved & set(model.group_indices(f"{s}_arm")))
    box_samples = sparse_samples(positions, opts.workspace_step)
    q = start.copy()
    for number, k in enumerate(box_samples):
        q[indices] = positions[k]
        for side in sides if number == 0 else moving:
            tcp = model.tcp_pose(q, side)
            point = tcp.position
            for axis in range(3):
                if point[axis] < lower_box[axis] or point[axis] > upper_box[axis]:
                    bound = lower_box[axis] if point[axis] < lower_box[axis] else upper_box[axis]
                    raise UnsafeTrajectory(
                        SafetyCheck.WORKSPACE,
                        tcp.frame,
                        float(times[k]),
                        float(point[axis]),
                        float(bound),
                        f"{AXES[axis]} leaves the tcp box",
                    )

    collision_samples = sparse_samples(positions, opts.collision_step)
    for k in collision_samples:
        q[indices] = positions[k]
        touching = model.self_collisions(q)
        if touching:
            a, b = touching[0]
            raise UnsafeTrajectory(
                SafetyCheck.SELF_COLLISION,
                f"{a}/{b}",
                float(times[k]),
                0.0,
                0.0,
                f"{len(touching)} link pair(s) touch",
            )
    return SafetyReport(
        tuple(SafetyCheck), int(times.size), int(box_samples.size), int(collision_samples.size)
    )
