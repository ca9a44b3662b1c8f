"""Seeded layouts: each scene object's (x, y, yaw) on the table, free of overlaps.

Fixed positions from the scene file are checked (on the table, inside the reachable band,
reached by an arm according to the FK reach map, not overlapping each other); the others
are drawn from `numpy.random.default_rng(seed)` inside the band, with a random yaw, until
their footprints (bounding rectangles plus a margin) overlap nothing placed before.
"""

import math
from dataclasses import dataclass

import numpy as np

from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.reach_map import ReachMap, default_reach_map
from maniskill.sim.scene_errors import LayoutError, SceneFileError
from maniskill.sim.scene_spec import ObjectPlacement, SceneSpec

#: Footprints keep this gap [m] between each other at start.
MARGIN = 0.01
_TRIES = 300
_RESTARTS = 30


@dataclass(frozen=True)
class TableSpec:
    """The table in base_link [m]: x from `near` to `far`, y within ±`half_width`, top at
    `height`."""

    near: float = 0.20
    far: float = 0.85
    half_width: float = 0.60
    height: float = 0.75


@dataclass(frozen=True)
class PlacementBand:
    """Where object centres may be placed [m] (base_link): the table band both arms' reach
    covers from home (docs/robot.md), further cut by the FK reach map."""

    x: tuple[float, float] = (0.30, 0.55)
    y: tuple[float, float] = (-0.40, 0.40)

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) [m] lies in the band."""
        return self.x[0] <= x <= self.x[1] and self.y[0] <= y <= self.y[1]

    def describe(self) -> str:
        """The band in words, for messages."""
        return (f"x {self.x[0]:.2f}..{self.x[1]:.2f} m, y {self.y[0]:.2f}..{self.y[1]:.2f} m "
                f"in base_link")


@dataclass(frozen=True)
class ObjectPose:
    """Where one object starts: centre (x, y) [m] in base_link, `yaw` [rad], `fixed` when
    the scene file gave the position."""

    id: str
    object: str
    x: float
    y: float
    yaw: float
    fixed: bool


@dataclass(frozen=True)
class Layout:
    """A scene's objects on the table for one seed."""

    scene: str
    seed: int
    poses: tuple[ObjectPose, ...]
    table: TableSpec

    def pose(self, ident: str) -> ObjectPose:
        """The pose of object `ident`.

        Raises:
            KeyError: no such object in the layout.
        """
        for pose in self.poses:
            if pose.id == ident:
                return pose
        raise KeyError(ident)


def footprint_corners(spec: ObjectSpec, x: float, y: float, yaw: float,
                      margin: float = MARGIN / 2) -> np.ndarray:
    """The 4 corners (4 x 2) [m] of the object's footprint, grown by `margin`, at a pose."""
    x0, x1, y0, y1 = spec.footprint
    local = np.array([[x0 - margin, y0 - margin], [x1 + margin, y0 - margin],
                      [x1 + margin, y1 + margin], [x0 - margin, y1 + margin]])
    c, s = math.cos(yaw), math.sin(yaw)
    corners: np.ndarray = local @ np.array([[c, s], [-s, c]]) + [x, y]
    return corners


def rectangles_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two convex quadrilaterals (4 x 2 corners) overlap (separating axes)."""
    low_a, high_a, low_b, high_b = a.min(axis=0), a.max(axis=0), b.min(axis=0), b.max(axis=0)
    if np.any(high_a <= low_b) or np.any(high_b <= low_a):
        return False
    for shape in (a, b):
        for i in range(4):
            edge = shape[(i + 1) % 4] - shape[i]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() or pb.max() <= pa.min():
                return False
    return True


def _on_table(corners: np.ndarray, table: TableSpec) -> bool:
    return bool(np.all(corners[:, 0] >= table.near) and np.all(corners[:, 0] <= table.far)
                and np.all(np.abs(corners[:, 1]) <= table.half_width))


def _check_fixed(spec: SceneSpec, placement: ObjectPlacement, obj: ObjectSpec,
                 band: PlacementBand, reach: ReachMap, table: TableSpec) -> None:
    assert placement.position is not None
    x, y = placement.position
    field = f"{placement.field}.position"
    where = f"({x:.3f}, {y:.3f}) m"
    if not band.contains(x, y):
        raise SceneFileError(spec.path, field, f"{where} is not a reachable placement: valid "
                             f"positions lie in {band.describe()}")
    if not reach.reaches(x, y):
        raise SceneFileError(spec.path, field, f"{where} is not a reachable placement: no arm "
                             f"reaches it pointing down (FK reach map); valid positions lie "
                             f"in {band.describe()}")
    corners = footprint_corners(obj, x, y, placement.yaw or 0.0, margin=0.0)
    if not _on_table(corners, table):
        raise SceneFileError(spec.path, field, f"'{placement.id}' at {where} hangs over the "
                             f"table's edge (x {table.near:.2f}..{table.far:.2f} m, y within "
                             f"±{table.half_width:.2f} m)")


def lay_out(spec: SceneSpec, seed: int, library: ObjectLibrary | None = None,
            reach: ReachMap | None = None, band: PlacementBand = PlacementBand(),
            table: TableSpec = TableSpec()) -> Layout:
    """The objects' start poses for `seed` (deterministic: same seed, same layout).

    Raises:
        SceneFileError: a fixed position off the band, not reached by an arm, over the
            table's edge, or overlapping another fixed object (file and field named).
        LayoutError: no free place found for a random object.
    """
    library = load_object_library() if library is None else library
    reach = default_reach_map() if reach is None else reach
    objects = {p.id: library.get(p.object) for p in spec.objects}
    rng = np.random.default_rng(seed)
    fixed: list[tuple[ObjectPose, np.ndarray]] = []
    for placement in spec.objects:
        if placement.position is None:
            continue
        obj = objects[placement.id]
        _check_fixed(spec, placement, obj, band, reach, table)
        yaw = placement.yaw if placement.yaw is not None else float(rng.uniform(-math.pi,
                                                                                math.pi))
        x, y = placement.position
        corners = footprint_corners(obj, x, y, yaw)
        for other, other_corners in fixed:
            if rectangles_overlap(corners, other_corners):
                raise SceneFileError(spec.path, f"{placement.field}.position",
                                     f"'{placement.id}' at ({x:.3f}, {y:.3f}) m overlaps "
                                     f"'{other.id}' at ({other.x:.3f}, {other.y:.3f}) m; move "
                                     f"one (footprints need a {MARGIN * 100:.0f} cm gap)")
        fixed.append((ObjectPose(placement.id, placement.object, x, y, yaw, True), corners))
    free = [p for p in spec.objects if p.position is None]
    # Largest footprints first: they are the hardest to fit.
    free.sort(key=lambda p: -_area(objects[p.id]))
    stuck = ""
    for _ in range(_RESTARTS):
        placed = list(fixed)
        failed = _place_free(free, objects, placed, rng, band, reach, table)
        if failed is None:
            poses = {pose.id: pose for pose, _ in placed}
            return Layout(spec.name, seed, tuple(poses[p.id] for p in spec.objects), table)
        stuck = failed
    raise LayoutError(spec.name, seed, _TRIES * _RESTARTS, stuck)


def _area(obj: ObjectSpec) -> float:
    x0, x1, y0, y1 = obj.footprint
    return (x1 - x0) * (y1 - y0)


def _place_free(free: list[ObjectPlacement], objects: dict[str, ObjectSpec],
                placed: list[tuple[ObjectPose, np.ndarray]], rng: np.random.Generator,
                band: PlacementBand, reach: ReachMap, table: TableSpec) -> str | None:
    """Places `free` into `placed`; returns the id that found no place, or None."""
    for placement in free:
        obj = objects[placement.id]
        for _ in range(_TRIES):
            x = float(rng.uniform(*band.x))
            y = float(rng.uniform(*band.y))
            yaw = (placement.yaw if placement.yaw is not None
                   else float(rng.uniform(-math.pi, math.pi)))
            corners = footprint_corners(obj, x, y, yaw)
            if not reach.reaches(x, y) or not _on_table(corners, table):
                continue
            if any(rectangles_overlap(corners, other) for _, other in placed):
                continue
            placed.append((ObjectPose(placement.id, placement.object, x, y, yaw, False),
                           corners))
            break
        else:
            return placement.id
    return None
