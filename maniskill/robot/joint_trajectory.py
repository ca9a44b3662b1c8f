"""A timed joint trajectory: sample times, positions and velocities of named joints.

The record the compiler hands to a controller backend. Between samples it is the cubic
Hermite curve through the samples' positions and velocities (so both are honoured);
before the first sample it holds the first position, after the last the last position,
at rest.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.read_only_array import read_only_array
from maniskill.robot.errors import TrajectoryError

Vector = NDArray[np.float64]


def _checked(values: object, shape: tuple[int, ...], what: str,
             joint_names: tuple[str, ...]) -> Vector:
    array = read_only_array(values)
    if array.shape != shape:
        raise TrajectoryError(f"{what} has shape {array.shape}, expected {shape}", joint_names)
    if not np.all(np.isfinite(array)):
        raise TrajectoryError(f"{what} holds values that are not finite", joint_names)
    return array


@dataclass(frozen=True)
class JointTrajectory:
    """`times` (N,) [s], strictly increasing; `positions` and `velocities` (N, J) [rad or m,
    rad/s or m/s], column j for `joint_names[j]`. Arrays are copied and read-only.

    Raises:
        TrajectoryError: no samples or joints, a repeated joint, shapes that disagree,
            values that are not finite, or times that do not increase.
    """

    joint_names: tuple[str, ...]
    times: Vector
    positions: Vector
    velocities: Vector

    def __post_init__(self) -> None:
        names = tuple(self.joint_names)
        if not names or len(set(names)) != len(names):
            raise TrajectoryError("joint names must be distinct and at least one", names)
        count = np.size(self.times)
        if count < 1:
            raise TrajectoryError("a trajectory needs at least one sample", names)
        times = _checked(self.times, (count,), "times", names)
        if np.any(np.diff(times) <= 0.0):
            index = int(np.flatnonzero(np.diff(times) <= 0.0)[0]) + 1
            raise TrajectoryError(f"times do not increase at sample {index} "
                                  f"({times[index - 1]:g} s then {times[index]:g} s)", names)
        object.__setattr__(self, "joint_names", names)
        object.__setattr__(self, "times", times)
        for field in ("positions", "velocities"):
            object.__setattr__(self, field, _checked(getattr(self, field), (count, len(names)),
                                                     field, names))

    @property
    def start(self) -> float:
        """The first sample's time [s]."""
        return float(self.times[0])

    @property
    def end(self) -> float:
        """The last sample's time [s]."""
        return float(self.times[-1])

    @property
    def duration(self) -> float:
        """`end - start` [s]."""
        return self.end - self.start

    def sample(self, time: float) -> tuple[Vector, Vector]:
        """Positions [rad or m] and velocities [rad/s or m/s] at `time` [s] (J values each)."""
        times = self.times
        if time <= times[0]:
            return self.positions[0].copy(), np.zeros(len(self.joint_names))
        if time >= times[-1]:
            return self.positions[-1].copy(), np.zeros(len(self.joint_names))
        k = int(np.searchsorted(times, time, side="right")) - 1
        h = float(times[k + 1] - times[k])
        s = (time - float(times[k])) / h
        p0, p1 = self.positions[k], self.positions[k + 1]
        m0, m1 = self.velocities[k] * h, self.velocities[k + 1] * h
        h00, h10, h01, h11 = (2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s,
                              -2 * s**3 + 3 * s**2, s**3 - s**2)
        d00, d10, d01, d11 = (6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1,
                              -6 * s**2 + 6 * s, 3 * s**2 - 2 * s)
        position: Vector = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1
        velocity: Vector = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h
        return position, velocity
