"""Poses, rotation conversions and the one optical <-> MuJoCo camera conversion."""

import numpy as np
import pytest

from maniskill.robot import Pose, flip_optical_mujoco
from maniskill.robot.rotations import (
    matrix_to_quaternion,
    matrix_to_rpy,
    quaternion_to_matrix,
    rotation_angle,
    rpy_to_matrix,
    z_to_direction,
)


def test_rpy_round_trip_and_urdf_order() -> None:
    rng = np.random.default_rng(0)
    for rpy in rng.uniform([-3, -1.5, -3], [3, 1.5, 3], size=(50, 3)):
        matrix = rpy_to_matrix(rpy)
        np.testing.assert_allclose(rpy_to_matrix(matrix_to_rpy(matrix)), matrix, atol=1e-12)
        np.testing.assert_allclose(quaternion_to_matrix(matrix_to_quaternion(matrix)), matrix,
                                   atol=1e-12)
        assert matrix_to_quaternion(matrix)[0] >= 0.0
    # Fixed axes: roll about x first, then yaw about the fixed z.
    np.testing.assert_allclose(rpy_to_matrix((np.pi / 2, 0, np.pi / 2)) @ [0, 1, 0], [0, 0, 1],
                               atol=1e-12)


def test_z_to_direction() -> None:
    for direction in ([1, 0, 0], [0, 0, -1], [0.3, -0.2, 0.9], [0, 0, 1]):
        rotation = z_to_direction(tuple(direction))
        np.testing.assert_allclose(rotation[:, 2], np.array(direction) / np.linalg.norm(direction),
                                   atol=1e-12)
        assert np.linalg.det(rotation) == pytest.approx(1.0)


def test_rotation_angle_is_precise_near_zero() -> None:
    small = rpy_to_matrix((1e-7, 0, 0))
    assert rotation_angle(np.eye(3), small) == pytest.approx(1e-7, rel=1e-6)
    assert rotation_angle(np.eye(3), rpy_to_matrix((0, 0, np.pi))) == pytest.approx(np.pi)


def test_flip_is_a_half_turn_about_x_and_its_own_inverse() -> None:
    optical = rpy_to_matrix((-2.268, 0.0, -1.5708))
    mujoco_camera = flip_optical_mujoco(optical)
    np.testing.assert_allclose(flip_optical_mujoco(mujoco_camera), optical)
    assert np.linalg.det(mujoco_camera) == pytest.approx(1.0)
    # Both look the same way: optical +z is MuJoCo's -z; optical y (down) is MuJoCo's -y (up).
    np.testing.assert_allclose(mujoco_camera[:, 2], -optical[:, 2])
    np.testing.assert_allclose(mujoco_camera[:, 1], -optical[:, 1])
    np.testing.assert_allclose(mujoco_camera[:, 0], optical[:, 0])


def test_pose_algebra() -> None:
    a = Pose("tool", "base_link", [0.1, 0.2, 0.3], rpy_to_matrix((0.1, 0.2, 0.3)))
    b = Pose("tip", "tool", [0.0, 0.0, 0.05], np.eye(3))
    tip = a.compose(b)
    assert (tip.frame, tip.reference) == ("tip", "base_link")
    np.testing.assert_allclose(tip.position, a.apply([0.0, 0.0, 0.05]))
    identity = a.inverse().compose(a)
    assert identity.distance_to(Pose("tool", "tool", [0, 0, 0], np.eye(3))) == pytest.approx(
        (0.0, 0.0), abs=1e-12)
    np.testing.assert_allclose(Pose.from_matrix("tool", "base_link", a.matrix).position,
                               a.position)
    with pytest.raises(ValueError, match="'tool' is given in 'base_link', not in 'tip'"):
        b.compose(a)
    with pytest.raises(ValueError):
        a.position[0] = 1.0  # read-only
    assert repr(b) == ("Pose('tip' in 'tool': xyz=(0.0000, 0.0000, 0.0500) m, "
                       "wxyz=(1.0000, 0.0000, 0.0000, 0.0000))")
