"""The minimum-area rectangle of points in the xy-plane."""

import numpy as np
import pytest

from maniskill.geometry.footprint_rectangle import footprint


def _turned_box(angle_deg: float, centre: tuple[float, float]) -> np.ndarray:
    angle = np.radians(angle_deg)
    turn = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    corners = np.array([[x, y] for x in (-0.09, 0.09) for y in (-0.07, 0.07)])
    # A filled cloud, not only corners: the hull has to find them.
    inner = np.random.default_rng(0).uniform([-0.09, -0.07], [0.09, 0.07], (200, 2))
    xy = np.vstack([corners, inner]) @ turn.T + centre
    return np.column_stack([xy, np.full(len(xy), 0.8)])


def test_a_turned_box_has_its_sides_axes_and_centre() -> None:
    rectangle = footprint(_turned_box(-126.0, (0.49, 0.06)))
    assert (rectangle.length, rectangle.width) == pytest.approx((0.18, 0.14))
    assert rectangle.centre == pytest.approx((0.49, 0.06))
    angle = np.radians(-126.0)
    # The short side runs along the box's own y axis, the long side along its x axis.
    assert abs(float(np.dot(rectangle.short_axis, [-np.sin(angle), np.cos(angle)]))) \
        == pytest.approx(1.0)
    assert abs(float(np.dot(rectangle.long_axis, [np.cos(angle), np.sin(angle)]))) \
        == pytest.approx(1.0)


def test_points_in_one_place_have_no_extent() -> None:
    rectangle = footprint(np.array([[0.3, -0.1, 0.76]] * 3))
    assert (rectangle.length, rectangle.width) == (0.0, 0.0)
    assert rectangle.centre == pytest.approx((0.3, -0.1))
