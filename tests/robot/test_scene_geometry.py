"""Obstacle and carried boxes from object points."""

import numpy as np
from scipy.spatial.transform import Rotation

from maniskill.robot.pose import Pose
from maniskill.robot.scene_geometry import CarriedBox, ObstacleBox


def _cup() -> np.ndarray:
    """A wall 45 mm round and 85 mm tall standing at (0.4, 0, 0.75)."""
    angles = np.linspace(0.0, 2.0 * np.pi, 72, endpoint=False)
    return np.array([[0.4 + 0.045 * np.cos(a), 0.045 * np.sin(a), 0.75 + h]
                     for h in np.linspace(0.0, 0.085, 9) for a in angles])


def test_an_object_carried_by_a_leaning_hand_keeps_its_own_upright_box() -> None:
    points = _cup()
    leaning = Rotation.from_euler("x", 150.0, degrees=True).as_matrix()  # 30 deg off down
    tool = Pose("left_tcp", "base_link", np.array([0.443, 0.0, 0.831]), leaning)
    carried = CarriedBox.upright_in("cup", "left_tcp", tool, points, 0.005)
    upright = ObstacleBox.upright_around("cup", points, 0.005)
    np.testing.assert_allclose(carried.half_extents, upright.half_extents, atol=1e-12)
    # Back in base_link it is the upright box; along the hand's own axes the cup's box
    # would be a third taller.
    np.testing.assert_allclose(tool.apply(carried.centre), upright.centre, atol=1e-12)
    np.testing.assert_allclose(tool.rotation @ carried.rotation, upright.rotation, atol=1e-12)
    along_hand = CarriedBox.around("cup", "left_tcp", tool.inverse().apply(points), 0.005)
    assert float(np.max(along_hand.half_extents)) > 1.3 * float(np.max(upright.half_extents))
