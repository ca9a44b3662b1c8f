"""The minimum-area rectangle around points in the xy-plane: an object's footprint.

Rotating calipers over the convex hull (scipy's Qhull): the best rectangle has a side on a
hull edge. Perception measures an object's length and width with it (docs/dsl.md); the scene
check turns an obstacle's box with it, so that a box standing at 45° is not checked as the
much larger axis-aligned square around it.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import ConvexHull, QhullError

Vector = NDArray[np.float64]

#: A footprint at least this fraction as wide as long is round (a disc or a square): its
#: rectangle's turn says nothing about the object.
ROUND = 0.85
#: A round footprint whose hull fills less than this of its rectangle is a disc.
DISC_FILL = 0.9


@dataclass(frozen=True)
class Footprint:
    """The minimum-area rectangle around the points in the xy-plane: its side lengths [m]
    (`length` ≥ `width`), the unit xy-direction of its short side (`short_axis`) and its
    centre (x, y) [m]."""

    length: float
    width: float
    short_axis: tuple[float, float]
    centre: tuple[float, float] = (0.0, 0.0)
    fill: float = 1.0  # the points' convex hull's area over the rectangle's

    @property
    def disc(self) -> bool:
        """Whether it is a disc: round, and its hull fills no more of the rectangle than a
        polygon round a circle does (π/4 of it; a square box fills all of it). A disc's
        rectangle may turn any way."""
        return self.round and self.fill < DISC_FILL

    @property
    def round(self) -> bool:
        """Whether it is round (`ROUND`)."""
        return self.width >= ROUND * self.length

    @property
    def long_axis(self) -> tuple[float, float]:
        """The unit xy-direction of the long side (the short one turned by -90°)."""
        return (self.short_axis[1], -self.short_axis[0])


def footprint(points: Vector) -> Footprint:
    """The minimum-area xy rectangle around `points` (N x 3 or N x 2, N ≥ 1) [m]."""
    xy = np.asarray(points, dtype=float)[:, :2]
    try:
        convex = ConvexHull(xy)
        hull, hull_area = xy[convex.vertices], float(convex.volume)  # a 2-D hull's volume
    except (QhullError, ValueError):  # collinear or too few points: the extreme pair
        hull, hull_area = xy, 0.0
    best: tuple[float, Vector, Vector] | None = None
    for start, end in zip(hull, np.roll(hull, -1, axis=0), strict=True):
        edge = end - start
        norm = float(np.linalg.norm(edge))
        if norm < 1e-12:
            continue
        along = edge / norm
        normal = np.array([-along[1], along[0]])
        area = float(np.ptp(hull @ along)) * float(np.ptp(hull @ normal))
        if best is None or area < best[0]:
            best = (area, along, normal)
    if best is None:  # every point in one place
        centre = xy.mean(axis=0) if len(xy) else np.zeros(2)
        return Footprint(0.0, 0.0, (0.0, 1.0), (float(centre[0]), float(centre[1])))
    area, along, normal = best
    a, b = hull @ along, hull @ normal
    short = normal if np.ptp(a) >= np.ptp(b) else along
    centre = along * (a.min() + a.max()) / 2.0 + normal * (b.min() + b.max()) / 2.0
    return Footprint(float(max(np.ptp(a), np.ptp(b))), float(min(np.ptp(a), np.ptp(b))),
                     (float(short[0]), float(short[1])), (float(centre[0]), float(centre[1])),
                     hull_area / area if area > 0.0 else 1.0)
