"""An object's dimensions from its points, as docs/dsl.md defines them (the scale references
every grounder reports and every offset class is a fraction of).

- `height`: the extent along +z;
- `length`, `width`: the longer and shorter side of the minimum-area rectangle around the
  points in the xy-plane;
- `depth`: the extent along the robot's x;
- `diameter`: twice the median horizontal distance of the points from the vertical axis
  through their centroid.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import ConvexHull, QhullError

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class Footprint:
    """The minimum-area rectangle around the points in the xy-plane: its side lengths [m]
    (`length` ≥ `width`) and the unit xy-direction of its short side (`short_axis`)."""

    length: float
    width: float
    short_axis: tuple[float, float]


def footprint(points: Vector) -> Footprint:
    """The minimum-area xy rectangle around `points` (N x 3, N ≥ 1) [m].

    Rotating calipers over the convex hull: the best rectangle has a side on a hull edge.
    """
    xy = np.asarray(points, dtype=float)[:, :2]
    try:
        hull = xy[ConvexHull(xy).vertices]
    except (QhullError, ValueError):  # collinear or too few points: the extreme pair
        hull = xy
    best: tuple[float, float, float, Vector] | None = None
    for start, end in zip(hull, np.roll(hull, -1, axis=0), strict=True):
        edge = end - start
        norm = float(np.linalg.norm(edge))
        if norm < 1e-12:
            continue
        along = edge / norm
        normal = np.array([-along[1], along[0]])
        a, b = hull @ along, hull @ normal
        extent_a, extent_b = float(np.ptp(a)), float(np.ptp(b))
        area = extent_a * extent_b
        if best is None or area < best[0]:
            short = normal if extent_a >= extent_b else along
            best = (area, max(extent_a, extent_b), min(extent_a, extent_b), short)
    if best is None:  # every point in one place
        return Footprint(0.0, 0.0, (0.0, 1.0))
    _, length, width, short = best
    return Footprint(length, width, (float(short[0]), float(short[1])))


def object_dimensions(points: Vector) -> dict[str, float]:
    """`height`, `length`, `width`, `depth` and `diameter` [m] of `points` (N x 3) in
    base_link (see the module docstring)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    rectangle = footprint(points)
    xy = points[:, :2]
    radii = np.linalg.norm(xy - xy.mean(axis=0), axis=1)
    return {
        "height": float(np.ptp(points[:, 2])),
        "length": rectangle.length,
        "width": rectangle.width,
        "depth": float(np.ptp(points[:, 0])),
        "diameter": float(2.0 * np.median(radii)),
    }
