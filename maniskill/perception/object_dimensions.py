"""An object's dimensions from its points, as docs/dsl.md defines them (the scale references
every grounder reports and every offset class is a fraction of).

- `height`: the extent along +z;
- `length`, `width`: the longer and shorter side of the minimum-area rectangle around the
  points in the xy-plane;
- `depth`: the extent along the robot's x;
- `diameter`: twice the median horizontal distance of the points from the vertical axis
  through their centroid.
"""

import numpy as np
from numpy.typing import NDArray

from maniskill.geometry.footprint_rectangle import footprint

Vector = NDArray[np.float64]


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
