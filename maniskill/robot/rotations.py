"""Rotation conversions used by the model files and the poses (scipy's `Rotation`).

Conventions: URDF roll-pitch-yaw are fixed-axis X, then Y, then Z, so
R = Rz(yaw) · Ry(pitch) · Rx(roll) (scipy's extrinsic "xyz"); quaternions are
(w, x, y, z) with w >= 0, as MuJoCo writes them.
"""

import warnings

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

Matrix = NDArray[np.float64]

_Z = np.array([0.0, 0.0, 1.0])


def rpy_to_matrix(rpy: tuple[float, float, float] | NDArray[np.float64]) -> Matrix:
    """The rotation matrix of URDF roll, pitch, yaw [rad]."""
    matrix: Matrix = Rotation.from_euler("xyz", np.asarray(rpy, dtype=float)).as_matrix()
    return matrix


def matrix_to_rpy(rotation: Matrix) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw [rad] of a rotation matrix (pitch in [-pi/2, pi/2]).

    At gimbal lock (pitch ±pi/2) the yaw is set to 0 and the roll takes it all.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # scipy's gimbal-lock notice
        roll, pitch, yaw = Rotation.from_matrix(np.asarray(rotation, dtype=float)).as_euler("xyz")
    return float(roll), float(pitch), float(yaw)


def matrix_to_quaternion(rotation: Matrix) -> tuple[float, float, float, float]:
    """The unit quaternion (w, x, y, z), w >= 0, of a rotation matrix."""
    q = Rotation.from_matrix(np.asarray(rotation, dtype=float)).as_quat(
        canonical=True, scalar_first=True
    )
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])


def quaternion_to_matrix(quaternion: tuple[float, float, float, float] | Matrix) -> Matrix:
    """The rotation matrix of a quaternion (w, x, y, z) (normalised first)."""
    q = np.asarray(quaternion, dtype=float)
    matrix: Matrix = Rotation.from_quat(q, scalar_first=True).as_matrix()
    return matrix


def z_to_direction(direction: tuple[float, float, float] | Matrix) -> Matrix:
    """The smallest rotation that maps +z onto the unit vector of `direction` (non-zero).

    Used to lay a URDF cylinder (along its local z) along a link segment.
    """
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    if float(np.dot(d, _Z)) < -1.0 + 1e-12:
        # Antiparallel: any half turn about a horizontal axis will do; take x.
        return np.diag([1.0, -1.0, -1.0])
    rotation, _ = Rotation.align_vectors(d[None, :], _Z[None, :])
    matrix: Matrix = rotation.as_matrix()
    return matrix


def rotation_angle(a: Matrix, b: Matrix) -> float:
    """The angle [rad] of the rotation that takes `a` to `b` (0 .. pi)."""
    relative = Rotation.from_matrix(np.asarray(a, dtype=float)).inv() * Rotation.from_matrix(
        np.asarray(b, dtype=float)
    )
    return float(relative.magnitude())
