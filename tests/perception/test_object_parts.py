"""An object's parts found from its points: here, its outline's sides in plan."""

import numpy as np

from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.object_parts import PARTS, outline_sides


def _cloud(points: np.ndarray) -> ColouredCloud:
    up = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    return ColouredCloud("sheet", points, up, np.ones_like(points))


def _grid(yaw_deg: float, wobble_m: float = 0.0) -> np.ndarray:
    """A 7 x 7 grid 35 mm apart, turned `yaw_deg`, its points moved up to `wobble_m`."""
    u, v = np.meshgrid(np.arange(7) * 0.035, np.arange(7) * 0.035)
    flat = np.column_stack([u.ravel() - 0.105, v.ravel() - 0.105])
    yaw = np.radians(yaw_deg)
    turn = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    xy = flat @ turn.T + [0.45, 0.1]
    xy += np.random.default_rng(0).uniform(-wobble_m, wobble_m, xy.shape)
    return np.column_stack([xy, np.full(len(xy), 0.756)])


def test_a_square_sheet_has_four_sides_of_seven_points_whichever_way_it_lies() -> None:
    for yaw in (0.0, 18.0, 45.0):
        sides = outline_sides(_cloud(_grid(yaw, wobble_m=0.002)))
        assert sorted(int(side.sum()) for side in sides) == [7, 7, 7, 7]
        edge = PARTS["edge"](_cloud(_grid(yaw, wobble_m=0.002)))
        assert int(edge.sum()) == 24  # the outer ring of the grid


def test_a_round_outline_has_no_sides_and_its_edge_is_all_of_it() -> None:
    angle = np.linspace(0.0, 2 * np.pi, 60, endpoint=False)
    rim = np.column_stack([0.4 + 0.03 * np.cos(angle), 0.03 * np.sin(angle),
                           np.full(60, 0.8)])
    assert outline_sides(_cloud(rim)) == []
    assert PARTS["edge"](_cloud(rim)).all()
