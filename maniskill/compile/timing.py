"""Time parametrisation of a joint path: TOPPRA under the operating limits, sampled at the
control rate (the algorithm half of the toppra split; the project's only toppra import).

Each segment is timed on its own, from rest to rest: a clamped cubic spline through its
joint waypoints (path parameter: cumulative joint distance [rad]) under per-joint velocity
and acceleration constraints — robot.yaml's operating limits times the speed scale.
TOPPRA enforces them at its grid points only, so the samples between them can exceed the
limits by a few per cent: the limits handed to toppra are `toppra_fraction` of the real
ones, the samples are checked against the real ones, and a segment that still exceeds
them is retimed with a tighter fraction (each retry at most `retry_factor` times the last,
less by the measured excess). The
duration is rounded up to a whole number of control periods by slowing the motion
uniformly (which lowers velocities and accelerations). After each segment that ends in a
gripper event or a dwell the arm holds still for the dwell, and the gripper event is at
the segment's arrival time.

`timing_curve` is the spline of a segment on its own, the curve every timed sample of the
segment lies on whatever the speed (what the scene check walks: `executed_path`).

`constant_velocity_timing` times the same path at one constant path speed, the fastest
that respects the same limits everywhere on it (ramps ignored): the reference that shows
what time-optimal timing buys.
"""

import functools
import logging
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import toppra
from numpy.typing import NDArray
from toppra.interpolator import propose_gridpoints

from maniskill.compile.joint_path import JointPath, JointSegment
from maniskill.compile.trajectory import GripperEvent, JointLimitsUsed, Trajectory
from maniskill.compile.trajectory_errors import TimingFailed, TimingStatus
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

logging.getLogger("toppra").setLevel(logging.WARNING)

#: Toppra's defaults for choosing its grid: the largest interpolation error between grid
#: points, and the fewest points.
GRID_ERROR = 1e-3
GRID_POINTS = 100


@dataclass(frozen=True)
class TimingOptions:
    """`speed_scale` (0, 1] multiplies robot.yaml's operating velocity and acceleration
    limits (with robot.yaml's own speed scale); `toppra_fraction` of those limits goes to
    toppra; a segment whose samples still exceed them is retimed up to `retries` times,
    each with the fraction times `retry_factor` or less (by the excess measured). `rate`
    [Hz] overrides the control rate."""

    speed_scale: float = 1.0
    toppra_fraction: float = 0.97
    retries: int = 4
    retry_factor: float = 0.93
    rate: float | None = None


@dataclass(frozen=True)
class TimedSegment:
    """One segment's samples from its own t = 0, at the control rate: times [s] (M,),
    positions, velocities, accelerations (M, J), and the toppra fraction that worked."""

    times: Vector
    positions: Vector
    velocities: Vector
    accelerations: Vector
    toppra_fraction: float


@dataclass(frozen=True)
class ConstantVelocityTiming:
    """Durations [s] of a path moved at constant path speed per segment (no ramps), the
    dwells included, and each segment's speed along the joint path [rad/s]."""

    segment_durations: tuple[float, ...]
    path_speeds: tuple[float, ...]
    dwell: float

    @property
    def duration(self) -> float:
        """The whole path's duration [s]."""
        return float(sum(self.segment_durations) + self.dwell)


def joint_limits(
    model: RobotModel, joint_names: tuple[str, ...], speed_scale: float
) -> tuple[Vector, Vector]:
    """Velocity [rad/s] and acceleration [rad/s²] limits of `joint_names`: the operating
    limits times `speed_scale`.

    Raises:
        ValueError: `speed_scale` is not in (0, 1].
        UnknownJointError: a joint the model does not have.
    """
    if not 0.0 < speed_scale <= 1.0:
        raise ValueError(f"speed scale must be in (0, 1], got {speed_scale}")
    velocity = np.array([model.operating_velocity(j) for j in joint_names]) * speed_scale
    acceleration = np.array([model.operating_acceleration(j) for j in joint_names]) * speed_scale
    return velocity, acceleration


def _runs(waypoints: Vector) -> tuple[list[int], NDArray[np.intp]]:
    """The waypoints the timing keeps (the first of each run of repeats within 1e-9 rad,
    the last waypoint for the last run) and, for every waypoint, the index of its run."""
    if len(waypoints) < 2 or np.all(np.max(np.abs(np.diff(waypoints, axis=0)), axis=1) > 1e-9):
        return list(range(len(waypoints))), np.arange(len(waypoints), dtype=np.intp)
    keep, run = [0], [0]
    for k in range(1, len(waypoints)):
        if np.max(np.abs(waypoints[k] - waypoints[keep[-1]])) > 1e-9:
            keep.append(k)
        run.append(len(keep) - 1)
    if keep[-1] != len(waypoints) - 1 and len(keep) > 1:
        keep[-1] = len(waypoints) - 1
    return keep, np.array(run, dtype=np.intp)


def _distinct(waypoints: Vector) -> Vector:
    return np.asarray(waypoints[_runs(waypoints)[0]], dtype=float)


def _spline(waypoints: Vector) -> tuple[Any, Vector]:
    distances = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    ss = np.concatenate([[0.0], np.cumsum(distances)])
    return toppra.SplineInterpolator(ss, waypoints, bc_type="clamped"), ss


@dataclass(frozen=True, eq=False)
class TimingCurve:
    """The curve in joint space that the timing moves one segment along, whatever the
    speed: the clamped cubic spline through its distinct joint waypoints, its path
    parameter the cumulative joint distance [rad]. `knots` (K,) is the path parameter at
    each of the segment's K waypoints (a repeated waypoint shares its run's); every timed
    sample of the segment is the curve at some parameter in [0, knots[-1]]."""

    knots: Vector
    rest: Vector  # the first waypoint [rad] (J,): the whole curve when it does not move
    spline: Any = None  # None: the segment does not move

    def at(self, s: Vector) -> Vector:
        """The joint positions [rad] (n x J) at path parameters `s` [rad] (n,)."""
        s = np.asarray(s, dtype=float)
        if self.spline is None:
            return np.repeat(self.rest[None, :], len(s), axis=0)
        return np.asarray(self.spline(s), dtype=float).reshape(len(s), -1)


def timing_curve(waypoints: Vector) -> TimingCurve:
    """The curve `time_segment` moves a segment through `waypoints` (K x J) [rad] along."""
    points = np.asarray(waypoints, dtype=float)
    keep, run = _runs(points)
    if len(keep) < 2:
        return TimingCurve(np.zeros(len(points)), points[0].copy())
    spline, ss = _spline(points[keep])
    return TimingCurve(np.asarray(ss[run], dtype=float), points[0].copy(), spline)


class _ConstantAccelerationProfile:
    """Toppra's path speeds at its grid points, as a motion along the path with constant
    acceleration between grid points (what toppra's `ParametrizeConstAccel` makes of them),
    sampled at many times at once: toppra's own evaluator loops over the samples in Python,
    once per derivative."""

    def __init__(self, grid: Vector, speeds: Vector) -> None:
        self.grid, self.speeds = np.asarray(grid, dtype=float), np.asarray(speeds, dtype=float)
        steps = np.diff(self.grid)
        self.accelerations = (self.speeds[1:] ** 2 - self.speeds[:-1] ** 2) / (2.0 * steps)
        self.starts = np.concatenate(
            [[0.0], np.cumsum(2.0 * steps / (self.speeds[:-1] + self.speeds[1:]))]
        )

    @property
    def duration(self) -> float:
        """The motion's duration [s]."""
        return float(self.starts[-1])

    def sample(self, path: Any, tau: Vector) -> tuple[Vector, Vector, Vector]:
        """Joint positions, velocities and accelerations of `path` at times `tau` [s]."""
        index = np.clip(
            np.searchsorted(self.starts, tau, side="right") - 1, 0, len(self.accelerations) - 1
        )
        dt = tau - self.starts[index]
        u = self.accelerations[index]
        v = self.speeds[index] + u * dt
        s = self.grid[index] + self.speeds[index] * dt + 0.5 * u * dt**2
        first = np.asarray(path(s, 1), dtype=float)
        positions = np.asarray(path(s), dtype=float)
        velocities = first * v[:, None]
        accelerations = np.asarray(path(s, 2), dtype=float) * (v**2)[:, None] + first * u[:, None]
        return positions, velocities, accelerations


@functools.lru_cache(maxsize=64)
def _constraints(
    fraction: float, velocity: tuple[float, ...], acceleration: tuple[float, ...]
) -> list[Any]:
    """Toppra's joint velocity and acceleration constraints at `fraction` of the limits
    (read-only once made, so the same limits share them)."""
    v, a = np.array(velocity) * fraction, np.array(acceleration) * fraction
    return [
        toppra.constraint.JointVelocityConstraint(np.stack([-v, v], axis=1)),
        toppra.constraint.JointAccelerationConstraint(np.stack([-a, a], axis=1)),
    ]


def time_segment(
    waypoints: Vector,
    velocity: Vector,
    acceleration: Vector,
    rate: float,
    options: TimingOptions,
    segment: int = 0,
) -> TimedSegment:
    """Times one rest-to-rest segment through `waypoints` (K x J) [rad] under `velocity`
    [rad/s] and `acceleration` [rad/s²] (J each), sampled at `rate` [Hz].

    Raises:
        TimingFailed: toppra finds no parametrisation (INFEASIBLE), or the samples exceed the
            limits after every retry (LIMITS_EXCEEDED), with the joint and the excess.
    """
    points = _distinct(np.asarray(waypoints, dtype=float))
    if len(points) < 2:
        zero = np.zeros((1, points.shape[1]))
        return TimedSegment(np.zeros(1), points[:1].copy(), zero, zero.copy(), 1.0)
    path, _ = _spline(points)
    # Toppra's own grid choice (its defaults), made once for every retry of the segment.
    grid = propose_gridpoints(path, max_err_threshold=GRID_ERROR, min_nb_points=GRID_POINTS)
    fraction = options.toppra_fraction
    detail = ""
    for _attempt in range(options.retries + 1):
        constraints = _constraints(
            fraction, tuple(float(v) for v in velocity), tuple(float(a) for a in acceleration)
        )
        algorithm = toppra.algorithm.TOPPRA(
            constraints, path, gridpoints=grid, parametrizer="ParametrizeConstAccel"
        )
        _, speeds, _ = algorithm.compute_parameterization(0.0, 0.0)
        if speeds is None or not np.all(np.isfinite(speeds)):
            raise TimingFailed(
                segment,
                TimingStatus.INFEASIBLE,
                f"toppra found no parametrisation of {len(points)} waypoints",
            )
        profile = _ConstantAccelerationProfile(grid, np.maximum(speeds, 0.0))
        duration = profile.duration
        count = max(1, int(np.ceil(duration * rate - 1e-9)))
        stretch = count / rate / duration
        times = np.arange(count + 1) / rate
        tau = np.minimum(times / stretch, duration)
        positions, velocities, accelerations = profile.sample(path, tau)
        velocities /= stretch
        accelerations /= stretch**2
        positions[0], positions[-1] = points[0], points[-1]
        velocities[0], velocities[-1] = 0.0, 0.0
        over_v = np.abs(velocities) / velocity
        over_a = np.abs(accelerations) / acceleration
        worst = max(float(over_v.max()), float(over_a.max()))
        if worst <= 1.0 + 1e-9:
            return TimedSegment(times, positions, velocities, accelerations, fraction)
        kind, ratios = (
            ("velocity", over_v) if over_v.max() >= over_a.max() else ("acceleration", over_a)
        )
        joint = int(np.unravel_index(np.argmax(ratios), ratios.shape)[1])
        detail = (
            f"{kind} of joint {joint} reaches {worst:.4f} x its limit "
            f"with toppra given {fraction:.3f} of it"
        )
        fraction *= min(options.retry_factor, 0.995 / worst)
    raise TimingFailed(segment, TimingStatus.LIMITS_EXCEEDED, detail)


def time_joint_path(
    model: RobotModel,
    path: JointPath,
    options: TimingOptions | None = None,
    artifact_hashes: Mapping[str, str] | None = None,
) -> Trajectory:
    """The timed trajectory of `path`: every segment rest to rest, dwells and gripper
    events between them, samples at the control rate from t = 0.

    Raises:
        ValueError: a speed scale outside (0, 1].
        TimingFailed: a segment cannot be timed within the limits.
    """
    opts = options or TimingOptions()
    rate = float(opts.rate or model.spec.control.rate)
    velocity, acceleration = joint_limits(model, path.joint_names, opts.speed_scale)
    times: list[Vector] = []
    positions: list[Vector] = []
    velocities: list[Vector] = []
    accelerations: list[Vector] = []
    events: list[GripperEvent] = []
    fraction = opts.toppra_fraction
    clock = 0.0
    for index, segment in enumerate(path.segments):
        timed = time_segment(segment.waypoints, velocity, acceleration, rate, opts, index)
        fraction = min(fraction, timed.toppra_fraction)
        skip = 0 if index == 0 else 1
        times.append(clock + timed.times[skip:])
        positions.append(timed.positions[skip:])
        velocities.append(timed.velocities[skip:])
        accelerations.append(timed.accelerations[skip:])
        clock += float(timed.times[-1])
        if segment.end is None:
            continue
        if segment.end.action != "keep" and segment.end.opening_m is not None:
            events.append(
                GripperEvent(
                    round(clock, 9), path.arm, segment.end.action, float(segment.end.opening_m)
                )
            )
        hold = round(segment.end.dwell_s * rate)
        if hold > 0:
            still = np.repeat(timed.positions[-1:], hold, axis=0)
            times.append(clock + np.arange(1, hold + 1) / rate)
            positions.append(still)
            velocities.append(np.zeros_like(still))
            accelerations.append(np.zeros_like(still))
            clock += hold / rate
    all_times = np.concatenate(times)
    # Whole control periods from 0: recompute from the sample index so that no rounding drifts.
    all_times = np.round(all_times * rate) / rate
    limits = JointLimitsUsed(
        tuple(float(v) for v in velocity),
        tuple(float(a) for a in acceleration),
        float(opts.speed_scale),
        float(fraction),
    )
    return Trajectory(
        path.joint_names,
        all_times,
        np.concatenate(positions),
        np.concatenate(velocities),
        np.concatenate(accelerations),
        tuple(events),
        limits,
        path.step,
        path.skill,
        path.arm,
        rate,
        dict(artifact_hashes or {}),
    )


def _constant_speed(
    segment: JointSegment, velocity: Vector, acceleration: Vector
) -> tuple[float, float]:
    points = _distinct(np.asarray(segment.waypoints, dtype=float))
    if len(points) < 2:
        return 0.0, 0.0
    path, ss = _spline(points)
    grid = np.linspace(ss[0], ss[-1], max(200, 20 * len(points)))
    first = np.abs(np.asarray(path(grid, 1)))
    second = np.abs(np.asarray(path(grid, 2)))
    with np.errstate(divide="ignore"):
        speed = min(float(np.min(velocity / first)), float(np.min(np.sqrt(acceleration / second))))
    return float(ss[-1]) / speed, speed


def constant_velocity_timing(
    model: RobotModel, path: JointPath, options: TimingOptions | None = None
) -> ConstantVelocityTiming:
    """The durations of `path` moved at one constant path speed per segment: the fastest
    speed for which every joint's velocity (q' ṡ) and acceleration (q'' ṡ²) stay within the
    same limits as `time_joint_path` (ramps at the ends ignored), plus the same dwells.

    Raises:
        ValueError: a speed scale outside (0, 1].
    """
    opts = options or TimingOptions()
    rate = float(opts.rate or model.spec.control.rate)
    velocity, acceleration = joint_limits(model, path.joint_names, opts.speed_scale)
    durations, speeds = [], []
    dwell = 0.0
    for segment in path.segments:
        duration, speed = _constant_speed(segment, velocity, acceleration)
        durations.append(duration)
        speeds.append(speed)
        if segment.end is not None:
            dwell += round(segment.end.dwell_s * rate) / rate
    return ConstantVelocityTiming(tuple(durations), tuple(speeds), dwell)
