"""The free floor of a container, on synthetic clouds: a hollow is found from shape alone,
a spot is chosen away from what is already there, and a full box is refused with the
measured value against the margin."""

import numpy as np
import pytest

from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.free_floor import (
    MARGIN_M,
    WALL_MARGIN_M,
    NoFreeFloor,
    choose_spot,
    container_floor,
    footprint_of,
)

#: Points every 4 mm, as the oracle samples them.
STEP = 0.004


def _grid(x0: float, x1: float, y0: float, y1: float, z: float) -> np.ndarray:
    xs, ys = np.arange(x0, x1 + 1e-9, STEP), np.arange(y0, y1 + 1e-9, STEP)
    x, y = np.meshgrid(xs, ys)
    return np.column_stack([x.ravel(), y.ravel(), np.full(x.size, z)])


def _wall(x0: float, x1: float, y0: float, y1: float, top: float) -> np.ndarray:
    """A vertical wall's face along a line from (x0, y0) to (x1, y1), from 0 to `top`."""
    length = float(np.hypot(x1 - x0, y1 - y0))
    s = np.linspace(0.0, 1.0, int(length / STEP) + 1)
    z = np.arange(0.0, top + 1e-9, STEP)
    ss, zz = np.meshgrid(s, z)
    return np.column_stack([x0 + ss.ravel() * (x1 - x0), y0 + ss.ravel() * (y1 - y0),
                            zz.ravel()])


def _cloud(name: str, points: np.ndarray, up: np.ndarray | None = None) -> ColouredCloud:
    normals = np.zeros_like(points)
    normals[:, 2] = 1.0 if up is None else up
    return ColouredCloud(name, points, normals, np.full_like(points, 0.5))


def _box(half_x: float = 0.12, half_y: float = 0.10, height: float = 0.07) -> ColouredCloud:
    """An open box centred on (0.5, 0): a floor 5 mm thick and four walls 5 mm thick."""
    cx, floor = 0.5, 0.005
    parts = [_grid(cx - half_x, cx + half_x, -half_y, half_y, floor)]
    for inset in (0.0, 0.005):
        hx, hy = half_x - inset, half_y - inset
        parts += [_wall(cx - hx, cx + hx, -hy, -hy, height),
                  _wall(cx - hx, cx + hx, hy, hy, height),
                  _wall(cx - hx, cx - hx, -hy, hy, height),
                  _wall(cx + hx, cx + hx, -hy, hy, height)]
    rim = _grid(cx - half_x, cx + half_x, -half_y, half_y, height)
    parts.append(rim[(np.abs(rim[:, 0] - cx) > half_x - 0.006)
                     | (np.abs(rim[:, 1]) > half_y - 0.006)])
    return _cloud("box", np.vstack(parts))


def _block(cx: float, cy: float, lx: float, ly: float, height: float) -> np.ndarray:
    """A solid block's top and sides standing on the box's floor (z from 5 mm)."""
    top = _grid(cx - lx / 2, cx + lx / 2, cy - ly / 2, cy + ly / 2, 0.005 + height)
    sides = [_wall(cx - lx / 2, cx + lx / 2, cy - ly / 2, cy - ly / 2, height),
             _wall(cx - lx / 2, cx + lx / 2, cy + ly / 2, cy + ly / 2, height)]
    return np.vstack([top, *(s + np.array([0.0, 0.0, 0.005]) for s in sides)])


def test_an_open_box_has_a_hollow_and_a_solid_block_has_none() -> None:
    floor = container_floor(_box())
    assert floor is not None
    assert floor.floor_z == pytest.approx(0.005)
    assert floor.rim_z == pytest.approx(0.07, abs=0.004)
    lo, hi = floor.cells.min(axis=0), floor.cells.max(axis=0)
    # Inside the walls' inner faces (x 0.385 .. 0.615, y -0.095 .. 0.095), to a cell.
    assert lo == pytest.approx([0.39, -0.09], abs=0.005)
    assert hi == pytest.approx([0.61, 0.09], abs=0.005)
    assert container_floor(_cloud("brick", _block(0.5, 0.0, 0.06, 0.03, 0.03))) is None
    # A tray too shallow to hold anything is no container.
    assert container_floor(_box(height=0.012)) is None


def test_two_objects_in_one_half_send_the_point_into_the_other_half() -> None:
    floor = container_floor(_box())
    assert floor is not None
    # The half x < 0.5 taken up to x = 0.49.
    others = {"lego": _block(0.44, -0.045, 0.10, 0.08, 0.03),
              "cup": _block(0.44, 0.05, 0.10, 0.07, 0.04),
              "far away": _block(0.9, 0.5, 0.05, 0.05, 0.04)}
    held = footprint_of("pen", _block(0.2, 0.3, 0.03, 0.08, 0.02))
    spot = choose_spot(floor, held, others)
    # The footprint (30 mm across x) lies in the free half, its margin kept.
    assert spot.centre[0] - held.width / 2 >= 0.49 + MARGIN_M - 0.0025
    assert spot.clearance >= WALL_MARGIN_M  # against the wall; the objects' margin kept
    assert spot.already == ("cup", "lego")
    x, y = (round(1000 * v) for v in spot.tool)
    assert spot.note("box") == (f"free floor: 2 objects already in 'box' (cup, lego); spot "
                                f"({x}, {y}) mm with {1000 * spot.clearance:.0f} mm clearance")


def test_the_tool_point_keeps_the_grip_offset_from_the_footprint() -> None:
    floor = container_floor(_box())
    assert floor is not None
    block = _block(0.2, 0.3, 0.06, 0.03, 0.02)
    plain = choose_spot(floor, footprint_of("brick", block), {})
    held = choose_spot(floor, footprint_of("brick", block, np.array([0.01, 0.0])), {})
    assert np.subtract(held.tool, held.centre) == pytest.approx([0.01, 0.0])
    assert plain.tool == plain.centre


def test_a_full_box_is_refused_with_the_footprint_and_the_free_area() -> None:
    floor = container_floor(_box(half_x=0.06, half_y=0.05))
    assert floor is not None
    others = {"brick": _block(0.5, 0.0, 0.07, 0.05, 0.03)}
    held = footprint_of("bowl", _block(0.2, 0.3, 0.06, 0.06, 0.03))
    with pytest.raises(NoFreeFloor) as caught:
        choose_spot(floor, held, others)
    assert caught.value.container == "box"
    assert str(caught.value) == (
        "no free floor left in 'box' for the 60 mm across footprint of 'bowl': the footprint "
        "clears what is there by at best -32.5 mm, less than the 6 mm margin; 48 cm² of its "
        "floor free, brick already there")


def test_of_equal_corners_the_one_nearest_where_the_tool_holds_the_object_is_taken() -> None:
    # An empty box: its four corners leave the same room. A brick held beyond its far right
    # corner goes into that corner; held near the robot on the left, into the near left one.
    floor = container_floor(_box())
    assert floor is not None
    far_right = choose_spot(floor, footprint_of("brick", _block(0.75, -0.25, 0.04, 0.04,
                                                                0.02)), {})
    near_left = choose_spot(floor, footprint_of("brick", _block(0.25, 0.25, 0.04, 0.04,
                                                                0.02)), {})
    assert far_right.centre[0] > 0.55 and far_right.centre[1] < -0.05
    assert near_left.centre[0] < 0.45 and near_left.centre[1] > 0.05
