"""Rotation conversions used by the model files and the poses (pure numpy).

Conventions: URDF roll-pitch-yaw are fixed-axis X, then Y, then Z, so
R = Rz(yaw) · Ry(pitch) · Rx(roll); quaternions are (w, x, y, z) with w >= 0,
as MuJoCo writes them.
"""

import math

import numpy as np
from numpy.typing import NDArray

Matrix = NDArray[np.float64]


def rpy_to_matrix(rpy: tuple[float, float, float] | NDArray[np.float64]) -> Matrix:
    """The rotation matrix of URDF roll, pitch, yaw [rad]."""
    roll, pitch, yaw = (float(a) for a in rpy)
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def matrix_to_rpy(rotation: Matrix) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw [rad] of a rotation matrix (pitch in [-pi/2, pi/2])."""
    r = np.asarray(rotation, dtype=float)
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    if math.hypot(r[0, 0], r[1, 0]) < 1e-12:  # gimbal lock: put all of the yaw into roll
        return math.atan2(-r[1, 2], r[1, 1]), pitch, 0.0
    return math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])


def matrix_to_quaternion(rotation: Matrix) -> tuple[float, float, float, float]:
    """The unit quaternion (w, x, y, z), w >= 0, of a rotation matrix."""
    r = np.asarray(rotation, dtype=float)
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = (0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s)
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = ((r[2, 1] - r[1, 2]) / s, 0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s)
    elif r[1, 1] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        q = ((r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        q = ((r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s)
    norm = math.sqrt(sum(c * c for c in q))
    sign = -1.0 if q[0] < 0.0 else 1.0
    w, x, y, z = (sign * c / norm for c in q)
    return w, x, y, z


def quaternion_to_matrix(quaternion: tuple[float, float, float, float] | Matrix) -> Matrix:
    """The rotation matrix of a quaternion (w, x, y, z) (normalised first)."""
    w, x, y, z = (float(c) for c in quaternion)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def z_to_direction(direction: tuple[float, float, float] | Matrix) -> Matrix:
    """A rotation that maps the +z axis onto the unit vector of `direction` (non-zero).

    Used to lay a URDF cylinder (along its local z) along a link segment.
    """
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, d))
    if c < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    v = np.cross(z, d)
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    result: Matrix = np.eye(3) + vx + vx @ vx / (1.0 + c)
    return result


def rotation_angle(a: Matrix, b: Matrix) -> float:
    """The angle [rad] of the rotation that takes `a` to `b` (0 .. pi)."""
    relative = np.asarray(a, dtype=float).T @ np.asarray(b, dtype=float)
    cos = (float(np.trace(relative)) - 1.0) / 2.0
    # acos loses precision near 0; use the skew part there.
    skew = np.array(
        [relative[2, 1] - relative[1, 2], relative[0, 2] - relative[2, 0],
         relative[1, 0] - relative[0, 1]]
    )
    return math.atan2(float(np.linalg.norm(skew)) / 2.0, cos)
