"""Seeded layouts: each scene object's (x, y, yaw) on the table, free of overlaps.

Fixed positions from the scene file are checked (on the table, inside the reachable band,
reached top-down by an arm in some torso posture according to the robot's reach map, not
overlapping each other); the others are drawn from `numpy.random.default_rng(seed)` inside
the band, with a random yaw, until a draw keeps every rule:

- its footprint (bounding rectangle) is on the table;
- it is reached: top-down by some arm in some posture (the reach map, any tool yaw) and,
  by the same arm and posture, at carry height over it (where a grasp lifts to); an object
  the scene's success predicates only carry things to, at carry height;
- every (object, target) pair of the success predicates (an object that must end in, or
  on, a target; and a container it must end in first, brought to the later target: a
  pour) can be done by one arm in one posture: the object reached top-down and
  the target at carry height, by the same arm and posture. The map is the robot's, so
  the rule is the same for every method and never asks where the compiler succeeds;
- its footprint keeps a gap to every other: `MARGIN`, and around either object's middle,
  where a gripper closing across its narrow side would reach past it, the hand's half
  width less that half side and the scene check's clearance (`HAND_CLEARANCE`), over at
  least the hand's thickness and that clearance along it, so the hand (robot.yaml's gripper
  box, 14 cm across, 4.4 cm thick) fits in between (`hand_room`).
"""

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from maniskill.geometry.footprint_rectangle import ROUND
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.reach_map import ReachMap, default_reach_map
from maniskill.sim.scene_errors import LayoutError, SceneFileError
from maniskill.sim.scene_spec import ObjectPlacement, SceneSpec
from maniskill.sim.success.task_success import TaskSuccess

#: Footprints keep this gap [m] between each other at start.
MARGIN = 0.01
#: What the hand keeps from its neighbours [m] beyond its own width: the scene check's 5 mm
#: margin and the 5 mm its obstacle boxes are grown by (`compile/scene_check_records.py`), so a
#: hand that fits here is not refused by the check (tests/compile/test_scene_collision.py).
HAND_CLEARANCE = 0.010
_TRIES = 300
_RESTARTS = 200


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
    covers from home (docs/robot.md), further cut by the reach map."""

    x: tuple[float, float] = (0.24, 0.62)
    y: tuple[float, float] = (-0.50, 0.50)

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
                      margin: float | tuple[float, float] = MARGIN / 2) -> np.ndarray:
    """The 4 corners (4 x 2) [m] of the object's footprint, grown by `margin` (or by
    (along its x, along its y) in its own frame), at a pose."""
    mx, my = (margin, margin) if isinstance(margin, float | int) else margin
    x0, x1, y0, y1 = spec.footprint
    c, s = math.cos(yaw), math.sin(yaw)
    # Plain floats: a layout makes tens of thousands of these, and numpy's per-call cost
    # is most of the time on 4 x 2 arrays.
    return np.array([(lx * c - ly * s + x, lx * s + ly * c + y)
                     for lx, ly in ((x0 - mx, y0 - my), (x1 + mx, y0 - my),
                                    (x1 + mx, y1 + my), (x0 - mx, y1 + my))])


def rectangles_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two convex quadrilaterals (4 x 2 corners) overlap (separating axes)."""
    pa, pb = a.tolist(), b.tolist()  # plain floats, as in footprint_corners
    for k in (0, 1):
        ka, kb = [p[k] for p in pa], [p[k] for p in pb]
        if max(ka) <= min(kb) or max(kb) <= min(ka):
            return False
    for shape in (pa, pb):
        for i in range(4):
            (ex0, ey0), (ex1, ey1) = shape[i], shape[(i + 1) % 4]
            ax, ay = ey0 - ey1, ex1 - ex0  # the edge's normal
            proj_a = [px * ax + py * ay for px, py in pa]
            proj_b = [px * ax + py * ay for px, py in pb]
            if max(proj_a) <= min(proj_b) or max(proj_b) <= min(proj_a):
                return False
    return True


def _on_table(corners: np.ndarray, table: TableSpec) -> bool:
    return all(table.near <= px <= table.far and abs(py) <= table.half_width
               for px, py in corners.tolist())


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
                             f"reaches it pointing down in any torso posture (the robot's "
                             f"reach map); valid positions lie in {band.describe()}")
    corners = footprint_corners(obj, x, y, placement.yaw or 0.0, margin=0.0)
    if not _on_table(corners, table):
        raise SceneFileError(spec.path, field, f"'{placement.id}' at {where} hangs over the "
                             f"table's edge (x {table.near:.2f}..{table.far:.2f} m, y within "
                             f"±{table.half_width:.2f} m)")


def carried_pairs(success: Sequence[TaskSuccess]) -> frozenset[tuple[str, str]]:
    """The (object, target) pairs of the success predicates: an object that must end in or
    on a target (the steps of a sequence looked into). An object that must end in one
    target and then, later in the sequence, in another is brought there in the first
    (Task C's bricks go into the cup, then into the box: the cup is poured over the box),
    so the first is carried to the second too."""
    pairs: set[tuple[str, str]] = set()

    def walk(predicate: object, ends: dict[str, str]) -> None:
        for step in getattr(predicate, "steps", ()):
            walk(step, ends)
        thing, target = getattr(predicate, "object", None), getattr(predicate, "target", None)
        if isinstance(thing, str) and isinstance(target, str):
            pairs.add((thing, target))
            before = ends.get(thing)
            if before is not None and before != target:
                pairs.add((before, target))
            ends[thing] = target

    for entry in success:
        walk(entry.predicate, {})
    return frozenset(pairs)


def hand_room(obj: ObjectSpec, x: float, y: float, yaw: float, hand_width: float,
              hand_thickness: float) -> tuple[np.ndarray, ...]:
    """The rectangles (corners, 4 x 2 each) [m] no other footprint may overlap: the
    footprint grown by `MARGIN`, and where a hand `hand_width` across closes over its
    narrow side at its middle (a grasp's usual place), a window reaching as far past the
    footprint as the hand does and `HAND_CLEARANCE` more; along the footprint, half the
    hand's width of its middle, and never less than the hand's `hand_thickness` and the
    clearance each side (a brick shorter than the hand is thick). A footprint about as wide
    as long (a square brick, a disc) may be closed across either side: a window for each."""
    x0, x1, y0, y1 = obj.footprint
    plain = footprint_corners(obj, x, y, yaw, margin=MARGIN)
    sides = (x1 - x0, y1 - y0)
    narrow_x = sides[0] <= sides[1]
    either = min(sides) >= ROUND * max(sides)
    windows = []
    for across_x in ((True, False) if either else (narrow_x,)):
        narrow, long = sides if across_x else sides[::-1]
        across = max(MARGIN, (hand_width - narrow) / 2 + HAND_CLEARANCE)
        # Negative on a long object: the middle only.
        length = max(min(long, hand_width / 2), hand_thickness + 2 * HAND_CLEARANCE)
        along = (length - long) / 2
        windows.append(footprint_corners(obj, x, y, yaw,
                                         margin=(across, along) if across_x else (along, across)))
    return (plain, *windows)


@dataclass(frozen=True, eq=False)
class _Placed:
    """An object laid out: its pose, its footprint's corners and the (posture, arm) pairs
    that grasp it top-down and that carry a held object over it."""

    pose: ObjectPose
    corners: np.ndarray
    room: tuple[np.ndarray, ...]
    grasped: frozenset[tuple[str, str]]
    carried: frozenset[tuple[str, str]]


@dataclass(frozen=True)
class _Rules:
    """What a draw must keep (see the module docstring)."""

    objects: dict[str, ObjectSpec]
    pairs: frozenset[tuple[str, str]]
    reach: ReachMap
    band: PlacementBand
    table: TableSpec

    @functools.cached_property
    def targets_only(self) -> frozenset[str]:
        """The objects things are carried to and that are never carried themselves."""
        return frozenset(t for _, t in self.pairs) - {o for o, _ in self.pairs}

    def place(self, placement: ObjectPlacement, x: float, y: float, yaw: float,
              placed: list[_Placed], fixed: bool = False) -> _Placed | None:
        """`placement` at (x, y, yaw) as laid out, or None where a rule is broken."""
        obj = self.objects[placement.id]
        corners = footprint_corners(obj, x, y, yaw, margin=0.0)
        if not _on_table(corners, self.table):
            return None
        carried = self.reach.carried_to(x, y)
        # Taken top-down, then lifted straight up to carry height.
        grasped = self.reach.grasped_from(x, y) & carried
        if not (carried if placement.id in self.targets_only else grasped):
            return None
        room = hand_room(obj, x, y, yaw, self.reach.hand_width, self.reach.hand_thickness)
        for other in placed:
            one_way = (other.pose.id, placement.id) in self.pairs and not (
                other.grasped & carried)
            other_way = (placement.id, other.pose.id) in self.pairs and not (
                grasped & other.carried)
            if one_way or other_way:
                return None
            # Each keeps its own gap: this one's hand from the other, and the other's from it.
            if any(rectangles_overlap(r, other.corners) for r in room) or any(
                    rectangles_overlap(corners, r) for r in other.room):
                return None
        pose = ObjectPose(placement.id, placement.object, x, y, yaw, fixed)
        return _Placed(pose, corners, room, grasped, carried)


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
    rules = _Rules(objects, carried_pairs(spec.success), reach, band, table)
    rng = np.random.default_rng(seed)
    fixed: list[_Placed] = []
    for placement in spec.objects:
        if placement.position is None:
            continue
        obj = objects[placement.id]
        _check_fixed(spec, placement, obj, band, reach, table)
        yaw = placement.yaw if placement.yaw is not None else float(rng.uniform(-math.pi,
                                                                                math.pi))
        x, y = placement.position
        corners = footprint_corners(obj, x, y, yaw)
        for other in fixed:
            if rectangles_overlap(corners, footprint_corners(
                    objects[other.pose.id], other.pose.x, other.pose.y, other.pose.yaw)):
                raise SceneFileError(spec.path, f"{placement.field}.position",
                                     f"'{placement.id}' at ({x:.3f}, {y:.3f}) m overlaps "
                                     f"'{other.pose.id}' at ({other.pose.x:.3f}, "
                                     f"{other.pose.y:.3f}) m; move one (footprints need a "
                                     f"{MARGIN * 100:.0f} cm gap)")
        pose = ObjectPose(placement.id, placement.object, x, y, yaw, True)
        fixed.append(_Placed(pose, footprint_corners(obj, x, y, yaw, margin=0.0),
                             hand_room(obj, x, y, yaw, reach.hand_width,
                                       reach.hand_thickness),
                             reach.grasped_from(x, y) & reach.carried_to(x, y),
                             reach.carried_to(x, y)))
    free = [p for p in spec.objects if p.position is None]
    # Largest footprints first: they are the hardest to fit.
    free.sort(key=lambda p: -_area(objects[p.id]))
    stuck = ""
    for _ in range(_RESTARTS):
        placed = list(fixed)
        failed = _place_free(free, rules, placed, rng)
        if failed is None:
            poses = {p.pose.id: p.pose for p in placed}
            return Layout(spec.name, seed, tuple(poses[p.id] for p in spec.objects), table)
        stuck = failed
    raise LayoutError(spec.name, seed, _TRIES * _RESTARTS, stuck)


def _area(obj: ObjectSpec) -> float:
    x0, x1, y0, y1 = obj.footprint
    return (x1 - x0) * (y1 - y0)


def _place_free(free: list[ObjectPlacement], rules: _Rules, placed: list[_Placed],
                rng: np.random.Generator) -> str | None:
    """Places `free` into `placed`; returns the id that found no place, or None."""
    for placement in free:
        for _ in range(_TRIES):
            x = float(rng.uniform(*rules.band.x))
            y = float(rng.uniform(*rules.band.y))
            yaw = (placement.yaw if placement.yaw is not None
                   else float(rng.uniform(-math.pi, math.pi)))
            done = rules.place(placement, x, y, yaw, placed)
            if done is not None:
                placed.append(done)
                break
        else:
            return placement.id
    return None
