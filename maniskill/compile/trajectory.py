"""The compiler's output: a timed, dense joint trajectory of one arm with its gripper events.

Samples are at the control rate (robot.yaml `control.rate`), from t = 0 at the robot's
current configuration; between gripper events the arm moves rest to rest. The record keeps
the limits the timing used and where it came from (step, skill, artifact hashes).
"""

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.trajectory_errors import JointPathError
from maniskill.read_only_array import read_only_array
from maniskill.robot.joint_trajectory import JointTrajectory

Vector = NDArray[np.float64]


def _checked(values: object, shape: tuple[int, ...], what: str, step: int) -> Vector:
    array = read_only_array(values)
    if array.shape != shape:
        raise JointPathError(step, f"trajectory {what} has shape {array.shape}, expected {shape}")
    return array


@dataclass(frozen=True)
class GripperEvent:
    """A gripper command at `time` [s] (the arm is at rest there): `arm`, `action`
    ("open" or "close") and the opening to command [m]."""

    time: float
    arm: str
    action: str
    opening_m: float


@dataclass(frozen=True)
class JointLimitsUsed:
    """The limits a trajectory was timed to, per joint (in `Trajectory.joint_names` order):
    velocity [rad/s] and acceleration [rad/s²] (robot.yaml's operating limits times
    `speed_scale`), and the fraction of them given to toppra (`toppra_fraction` ≤ 1)."""

    velocity: tuple[float, ...]
    acceleration: tuple[float, ...]
    speed_scale: float
    toppra_fraction: float


@dataclass(frozen=True, eq=False)
class Trajectory:
    """`times` (N,) [s] at the control rate from 0; `positions`, `velocities`,
    `accelerations` (N, J) [rad, rad/s, rad/s²], column j for `joint_names[j]` (the arm's
    joints; every other joint stays at the start configuration). Arrays are read-only.

    Raises:
        JointPathError: arrays whose shapes disagree.
    """

    joint_names: tuple[str, ...]
    times: Vector
    positions: Vector
    velocities: Vector
    accelerations: Vector
    gripper_events: tuple[GripperEvent, ...]
    limits: JointLimitsUsed
    step: int
    skill: str
    arm: str
    control_rate: float
    artifact_hashes: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        count = int(np.size(self.times))
        shape = (count, len(self.joint_names))
        object.__setattr__(self, "joint_names", tuple(self.joint_names))
        object.__setattr__(self, "times", _checked(self.times, (count,), "times", self.step))
        for name in ("positions", "velocities", "accelerations"):
            object.__setattr__(self, name, _checked(getattr(self, name), shape, name, self.step))
        object.__setattr__(self, "gripper_events", tuple(self.gripper_events))
        object.__setattr__(self, "artifact_hashes", dict(sorted(self.artifact_hashes.items())))

    @property
    def duration(self) -> float:
        """The last sample's time [s]."""
        return float(self.times[-1])

    @property
    def sample_count(self) -> int:
        """The number of samples N."""
        return int(self.times.size)

    def to_joint_trajectory(self) -> JointTrajectory:
        """The record the MuJoCo controller follows (times, positions, velocities).

        Raises:
            TrajectoryError: as `JointTrajectory` (never for a trajectory the timing built).
        """
        return JointTrajectory(self.joint_names, self.times, self.positions, self.velocities)
