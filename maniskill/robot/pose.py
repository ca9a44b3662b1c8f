"""A rigid pose that names its frames: where `frame` is, expressed in `reference`."""

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.read_only_array import read_only_array
from maniskill.robot.rotations import matrix_to_quaternion, rotation_angle

Vector = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Pose:
    """The pose of `frame` in `reference`: `position` [m] (3,) and `rotation` (3x3), whose
    columns are `frame`'s axes in `reference`. The arrays are read-only."""

    frame: str
    reference: str
    position: Vector = field(repr=False)
    rotation: Vector = field(repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", read_only_array(self.position, (3,)))
        object.__setattr__(self, "rotation", read_only_array(self.rotation, (3, 3)))

    def __repr__(self) -> str:
        x, y, z = self.position
        w, qx, qy, qz = self.quaternion_wxyz
        return (f"Pose({self.frame!r} in {self.reference!r}: xyz=({x:.4f}, {y:.4f}, {z:.4f}) m,"
                f" wxyz=({w:.4f}, {qx:.4f}, {qy:.4f}, {qz:.4f}))")

    @classmethod
    def from_matrix(cls, frame: str, reference: str, matrix: Vector) -> "Pose":
        """The pose of a 4x4 homogeneous transform."""
        m = np.asarray(matrix, dtype=float)
        return cls(frame, reference, m[:3, 3], m[:3, :3])

    @property
    def quaternion_wxyz(self) -> tuple[float, float, float, float]:
        """The rotation as a unit quaternion (w, x, y, z), w >= 0."""
        return matrix_to_quaternion(self.rotation)

    @property
    def matrix(self) -> Vector:
        """The 4x4 homogeneous transform (maps `frame` coordinates to `reference`)."""
        m = np.eye(4)
        m[:3, :3] = self.rotation
        m[:3, 3] = self.position
        return m

    def apply(self, points: Vector) -> Vector:
        """Points (Nx3 or 3,) [m] given in `frame`, expressed in `reference`."""
        p = np.asarray(points, dtype=float)
        result: Vector = p @ self.rotation.T + self.position
        return result

    def inverse(self) -> "Pose":
        """The pose of `reference` in `frame`."""
        rotation = self.rotation.T
        return Pose(self.reference, self.frame, -rotation @ self.position, rotation)

    def compose(self, other: "Pose") -> "Pose":
        """`other` (a pose in this pose's `frame`) expressed in this pose's `reference`.

        Raises:
            ValueError: `other` is not expressed in this pose's `frame`.
        """
        if other.reference != self.frame:
            raise ValueError(f"cannot compose: {other.frame!r} is given in {other.reference!r}, "
                             f"not in {self.frame!r}")
        return Pose(other.frame, self.reference, self.apply(other.position),
                    self.rotation @ other.rotation)

    def distance_to(self, other: "Pose") -> tuple[float, float]:
        """(position difference [m], rotation angle [rad]) between two poses."""
        return (float(np.linalg.norm(self.position - other.position)),
                rotation_angle(self.rotation, other.rotation))
