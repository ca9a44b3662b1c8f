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


def test_a_near_square_box_is_round_but_not_a_disc_and_a_disc_is_both() -> None:
    oblong = footprint(_turned_box(30.0, (0.4, 0.0)))  # 18 x 14 cm
    box = footprint(np.array([[x, y, 0.8] for x in np.linspace(-0.12, 0.12, 13)
                              for y in np.linspace(-0.14, 0.14, 15)]))
    assert box.round and not box.disc and box.fill == pytest.approx(1.0)
    angles = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    disc = footprint(np.column_stack([0.06 * np.cos(angles), 0.06 * np.sin(angles),
                                      np.zeros(72)]))
    assert disc.round and disc.disc and disc.fill == pytest.approx(np.pi / 4, abs=0.02)
    assert not oblong.round and not oblong.disc
