"""The parts of an object found on its coloured cloud from geometry and colour alone: which
points are its top, rim, wall, head, handle, cap, tip, edge, ... (the vocabulary of
`grammar/keypoint_words.yaml`). No part names come from the simulator or the camera.

Every part is a mask over the cloud's points. Heights are measured from the cloud's lowest
point; "lateral" points have normals within 60 degrees of horizontal.
"""

from collections.abc import Callable
from itertools import pairwise

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import ConvexHull, QhullError

from maniskill.perception.coloured_cloud import ColouredCloud

Vector = NDArray[np.float64]
Mask = NDArray[np.bool_]

#: A footprint at least this many times longer than wide is elongated (pens, tools).
ELONGATED = 2.5
#: Height bands, as fractions of the object's height.
TOP_BAND, BOTTOM_BAND, HEAD_REACH, CAP_BAND = 0.12, 0.15, 0.35, 0.2
#: A handle is at least this wide [m], measured in bins this long [m] along the object,
#: and its width stays within this fraction of where it starts.
HANDLE_MIN_M, HANDLE_BIN_M, HANDLE_EVEN = 0.010, 0.01, 0.3
#: How far [m] a rim reaches down from the top, at least.
RIM_DEPTH_M = 0.006
#: An edge is the points within this [m] of the footprint's outline, along sides of it at
#: least this long [m] (shorter ones cut a rounded corner).
EDGE_BAND_M, SIDE_MIN_M = 0.015, 0.03
#: Hull edges turning less than this [deg] from the one before are one side.
SIDE_TURN_DEG = 20.0
#: A part colour matches points within this RGB distance of it (and nearer it than any
#: other colour of the vocabulary).
COLOUR_TOLERANCE = 0.35


def heights(cloud: ColouredCloud) -> Vector:
    """Every point's height [m] above the cloud's lowest point."""
    return np.asarray(cloud.points[:, 2] - cloud.points[:, 2].min())


def principal_axis(points: Vector) -> Vector:
    """The horizontal direction (unit, z 0) along which the points spread most."""
    xy = points[:, :2] - points[:, :2].mean(axis=0)
    if len(xy) < 2 or float(np.abs(xy).max()) < 1e-9:
        return np.array([1.0, 0.0, 0.0])
    _, _, rows = np.linalg.svd(xy, full_matrices=False)
    axis = rows[0] if rows[0][0] >= 0 else -rows[0]
    return np.array([axis[0], axis[1], 0.0])


def footprint_extents(points: Vector) -> tuple[float, float]:
    """The points' horizontal extent [m] along their principal axis and across it."""
    axis = principal_axis(points)[:2]
    across = np.array([-axis[1], axis[0]])
    xy = points[:, :2]
    return float(np.ptp(xy @ axis)), float(np.ptp(xy @ across))


def is_elongated(cloud: ColouredCloud) -> bool:
    """Long and thin in plan (a pen, a tool, a cable)."""
    length, width = footprint_extents(cloud.points)
    return length > ELONGATED * max(width, 1e-6)


def _lateral(cloud: ColouredCloud) -> Mask:
    return np.asarray(np.abs(cloud.normals[:, 2]) < 0.5)


def _top(cloud: ColouredCloud) -> Mask:
    h = heights(cloud)
    up = cloud.normals[:, 2] > 0.7
    band = h >= h.max() - max(TOP_BAND * h.max(), RIM_DEPTH_M)
    highest = np.asarray(up & band)
    return highest if highest.any() else np.asarray(band)


def _bottom(cloud: ColouredCloud) -> Mask:
    h = heights(cloud)
    return np.asarray(h <= max(BOTTOM_BAND * h.max(), RIM_DEPTH_M))


def _rim(cloud: ColouredCloud) -> Mask:
    h = heights(cloud)
    return np.asarray(h >= h.max() - max(TOP_BAND * h.max(), RIM_DEPTH_M))


def _head(cloud: ColouredCloud) -> Mask:
    """What sits on top: the points within HEAD_REACH of the object's height from the
    middle of its top (the points within a tenth of its height of the highest: between a
    teddy bear's two ears, not on one of them), in its upper half (a toy's head, even one
    set forward of its body)."""
    h = heights(cloud)
    top = cloud.points[h >= 0.9 * h.max()].mean(axis=0)
    near = np.linalg.norm(cloud.points - top, axis=1) <= HEAD_REACH * h.max()
    return np.asarray(near & (h >= 0.5 * h.max()))


def _cap(cloud: ColouredCloud) -> Mask:
    h = heights(cloud)
    return np.asarray(h >= (1.0 - CAP_BAND) * h.max())


def _neck(cloud: ColouredCloud) -> Mask:
    h = heights(cloud)
    return np.asarray((h >= (1.0 - 2 * CAP_BAND) * h.max()) & (h < (1.0 - CAP_BAND) * h.max()))


def _handle(cloud: ColouredCloud) -> Mask:
    """An elongated object's longest stretch of even width a hand can hold (at least
    HANDLE_MIN_M across: a screwdriver's grip, not its shaft; a wrench's shank, not its
    head); on a round one, what sticks out of the main body (a mug's handle)."""
    points = cloud.points
    if is_elongated(cloud):
        axis = principal_axis(points)
        across = np.array([-axis[1], axis[0], 0.0])
        along = points @ axis
        bins = np.floor((along - along.min()) / HANDLE_BIN_M).astype(int)
        widths = [float(np.ptp(points[bins == b] @ across)) if (bins == b).any() else 0.0
                  for b in range(int(bins.max()) + 1)]
        best: tuple[int, int] = (0, -1)
        start = 0
        for b in range(1, len(widths) + 1):
            ends = b == len(widths) or widths[b] < HANDLE_MIN_M or (
                abs(widths[b] - widths[start]) > HANDLE_EVEN * widths[start])
            if ends:
                if widths[start] >= HANDLE_MIN_M and b - start > best[1] - best[0] + 1:
                    best = (start, b - 1)
                start = b
        if best[1] < best[0]:
            return np.zeros(len(points), dtype=bool)
        return np.asarray((bins >= best[0]) & (bins <= best[1]))
    centre = np.median(points[:, :2], axis=0)
    radial = np.linalg.norm(points[:, :2] - centre, axis=1)
    body = float(np.percentile(radial, 60))
    out = radial > 1.25 * body
    return np.asarray(out) if out.any() else np.zeros(len(points), dtype=bool)


def _tip(cloud: ColouredCloud) -> Mask:
    """The top of an upright object (a cone's apex); an elongated one's thinner end."""
    if is_elongated(cloud):
        return ~_handle(cloud)
    h = heights(cloud)
    return np.asarray(h >= h.max() - max(0.05 * h.max(), 0.003))


def outline_sides(cloud: ColouredCloud) -> list[Mask]:
    """The sides of the object's outline in plan: the edges of its footprint's convex hull,
    those that turn less than `SIDE_TURN_DEG` from the one before merged into one side (a
    settled cloth's border is not quite straight), each at least `SIDE_MIN_M` long, as the
    points within `EDGE_BAND_M` of it (a towel's four edges, whatever way it lies; a
    square's principal axis is any direction)."""
    xy = cloud.points[:, :2]
    try:
        hull = ConvexHull(xy)
    except QhullError:  # all in a line, or fewer than three points
        return []
    corners = xy[hull.vertices]  # counter-clockwise
    heading = np.arctan2(*(np.roll(corners, -1, axis=0) - corners).T[::-1])
    turn = np.degrees(np.abs((heading - np.roll(heading, 1) + np.pi) % (2 * np.pi) - np.pi))
    starts = np.flatnonzero(turn >= SIDE_TURN_DEG)
    if len(starts) == 0:
        return []
    sides = []
    for k, start in enumerate(starts):
        end = starts[(k + 1) % len(starts)]
        count = (end - start) % len(corners) or len(corners)
        chain = corners[(start + np.arange(count + 1)) % len(corners)]
        if float(np.linalg.norm(chain[-1] - chain[0])) < SIDE_MIN_M:
            continue
        near = np.zeros(len(xy), dtype=bool)
        for a, b in pairwise(chain):
            length = max(float(np.linalg.norm(b - a)), 1e-9)
            t = np.clip((xy - a) @ (b - a) / length ** 2, 0.0, 1.0)
            near |= np.linalg.norm(xy - (a + t[:, None] * (b - a)), axis=1) <= EDGE_BAND_M
        sides.append(near)
    return sides


def _edge(cloud: ColouredCloud) -> Mask:
    """The outline of the object in plan: points within `EDGE_BAND_M` of its footprint's
    border (a towel's edges, a box's rim seen from above)."""
    sides = outline_sides(cloud)
    if not sides:
        return np.ones(len(cloud), dtype=bool)
    return np.asarray(np.logical_or.reduce(sides))


def _corner(cloud: ColouredCloud) -> Mask:
    xy = cloud.points[:, :2]
    axis = principal_axis(cloud.points)[:2]
    across = np.array([-axis[1], axis[0]])
    u, v = xy @ axis, xy @ across
    near_u = np.minimum(u - u.min(), u.max() - u) <= 0.02
    near_v = np.minimum(v - v.min(), v.max() - v) <= 0.02
    return np.asarray(near_u & near_v)


def _everything(cloud: ColouredCloud) -> Mask:
    return np.ones(len(cloud), dtype=bool)


#: Each part's mask. `centre`, `centre_line` and `opening` are whole-object regions: the
#: resolver takes their centre point (an opening's centre lies on no surface).
PARTS: dict[str, Callable[[ColouredCloud], Mask]] = {
    "body": _everything,
    "side": _lateral,
    "wall": _lateral,
    "rim": _rim,
    "opening": _rim,
    "top": _top,
    "bottom": _bottom,
    "base": _bottom,
    "handle": _handle,
    "neck": _neck,
    "cap": _cap,
    "head": _head,
    "tip": _tip,
    "edge": _edge,
    "corner": _corner,
    "centre": _everything,
    "centre_line": _everything,
}


def colour_mask(cloud: ColouredCloud, colour: str,
                palette: dict[str, tuple[float, float, float]]) -> Mask:
    """The points of `colour`: within COLOUR_TOLERANCE of it and nearer it than any other
    colour of `palette`."""
    names = list(palette)
    rgb = np.array([palette[n] for n in names])
    distances = np.linalg.norm(cloud.colours[:, None, :] - rgb[None, :, :], axis=2)
    mine = names.index(colour)
    return np.asarray((distances.argmin(axis=1) == mine) & (distances[:, mine] <= COLOUR_TOLERANCE))
