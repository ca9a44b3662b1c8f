"""Where a held object is let go in a container: a spot of the container's free floor that
the object's footprint fits, chosen from what is already there, not the container's centre.

**A container** is found from its cloud's shape alone (`container_floor`): a hollow with a
floor below its rim. The cloud is rasterised in plan (`CELL_M` cells, each keeping its
highest point); a cell whose top reaches half the object's height is rim or wall. The cells
below that which the walls enclose (not reachable from outside through low cells, 4-connected
so that a wall's diagonal steps do not leak), in pieces of at least `MIN_HOLLOW_M2` most of
whose cells hold points (the floor is seen), are the hollow; its floor (the 10th percentile
of the heights of its points that face up) lies at least `MIN_DEPTH_M` below the rim. An
open box, a cup and a bowl have one; a brick, a penguin, a pen or an L-shaped key do not.

**Already there**: another object with at least `INSIDE_POINTS` points over the hollow and
below the rim (the object being placed never counts).

**The footprint** (`footprint_of`) is the held object's minimum-area rectangle in plan as it
is grounded now, a disc where it is round; the tool keeps its orientation on the way over the
container, so the footprint arrives turned as it is. The tool point (between the fingers) sits
`grip` from the footprint's centre, where the grasp was grounded (zero when unknown).

**A spot fits** (`choose_spot`) when the footprint centred on it keeps `WALL_MARGIN_M` from
every wall point (the container's points more than `FLOOR_STEP_M` above its floor) and
`MARGIN_M` from every point of an object already there, in plan; and when the open hand
clears what rises above the rim: the hand is 140 mm across its fingers' plane and the
closing axis is not known here, so no point above the rim (of any object but the held one
and the container) lies within `HAND_REACH_M` of the tool point in plan. The walls
themselves cannot meet the hand: the compiler's `move_above_target` keeps the held object's
lowest point above the container's top, and the fingers hold it higher up. Clearances are
measured on the hollow's raster (a taken cell's point may lie anywhere in it: half a cell is
taken off).

Of the spots that fit (the hollow's cell centres), the tight ones (within two cells of the
margin: against a wall or an object) are kept, so that objects pack from the walls in; of
those the one that leaves the widest free disc on the floor for what comes next, ties (to
`ROOM_TIE_M`, two raster cells) broken by the nearest to where the tool holds the object
now (to the millimetre), then by x and y: deterministic. Room left that differs by less than
two cells is noise of the raster and of the footprint, which turns a little between the look
before the grasp and the one after; the distance is not: the arm already reaches where it
holds the object, and the carry there is the shortest. (Nearest the robot, base_link's
origin, chose the near wall of a box close in front of the torso, where an arm cannot fold
in to let go: the blue bowl's layout 11, 30 cm in front of the robot, and the elephant's
layout 7, 27 cm.) None fitting is `NoFreeFloor`,
naming the container, the footprint, the measured value against its limit, the free area
and what is already there.
"""

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage
from scipy.spatial import cKDTree

from maniskill.geometry.footprint_rectangle import footprint
from maniskill.perception.coloured_cloud import ColouredCloud

Vector = NDArray[np.float64]

#: The plan raster's cell [m].
CELL_M = 0.005
#: A cell whose highest point reaches this fraction of the object's height is rim or wall.
RIM_FRACTION = 0.5
#: An object less tall than this [m] has no hollow.
MIN_DEPTH_M = 0.015
#: A hollow (each enclosed piece) is at least this big [m²]: a gap between a toy's legs is
#: none.
MIN_HOLLOW_M2 = 4e-4
#: A hollow's piece is seen where at least this share of its cells hold points.
SEEN = 0.5
#: A container's points more than this [m] above its floor are walls to keep clear of.
FLOOR_STEP_M = 0.010
#: The footprint keeps at least this [m] from walls and objects already there (the
#: grounding error and the drop on letting go; the goal tests pack with 6 mm gaps).
MARGIN_M = 0.006
#: ... and at least this [m] from the walls, which a footprint meets from inside (the
#: README's 64 x 32 mm brick in the 82 mm black cup clears them by 5 mm).
WALL_MARGIN_M = 0.002
#: The open hand's reach [m] from the tool point: half its 140 mm across the fingers' plane.
HAND_REACH_M = 0.070
#: An object with at least this many points over the hollow, below the rim, is already there.
INSIDE_POINTS = 10
#: Spots whose distances from the tool agree to this [m] are equally near.
TIE_M = 0.001
#: Spots whose room left agrees to this [m] (two raster cells) leave equal room.
ROOM_TIE_M = 2 * CELL_M
#: Obstacle points are merged to one per plan cell this big [m] before measuring.
MERGE_M = 0.002


class NoFreeFloor(Exception):
    """No spot of `container`'s floor fits the footprint (`why` says what was measured); the
    grounder turns it into GroundingFailed with the step."""

    def __init__(self, container: str, why: str) -> None:
        self.container, self.why = container, why
        super().__init__(why)


@dataclass(frozen=True, eq=False)
class ContainerFloor:
    """A container's hollow: the centres (M x 2) [m] of its cells, the cell size [m], its
    floor's and rim's heights [m], and its walls' points in plan (K x 2) [m]."""

    name: str
    cells: Vector
    cell: float
    floor_z: float
    rim_z: float
    walls: Vector

    @property
    def centre(self) -> Vector:
        """The middle of the hollow's cells [m] (x, y)."""
        return np.asarray((self.cells.min(axis=0) + self.cells.max(axis=0)) / 2)

    def over(self, points: Vector) -> NDArray[np.bool_]:
        """Which of `points` (N x 3) lie over the hollow, not above the rim."""
        index = {tuple(c) for c in np.floor(self.cells / self.cell).astype(int).tolist()}
        keys = np.floor(points[:, :2] / self.cell).astype(int).tolist()
        inside = np.array([tuple(k) in index for k in keys], dtype=bool)
        return np.asarray(inside & (points[:, 2] <= self.rim_z))


def container_floor(cloud: ColouredCloud, cell: float = CELL_M) -> ContainerFloor | None:
    """The hollow of `cloud`'s object, or None when it has none (see the module docstring)."""
    points = np.asarray(cloud.points)
    if len(points) == 0 or not np.isfinite(points).all():
        return None
    low, high = float(points[:, 2].min()), float(points[:, 2].max())
    if high - low < MIN_DEPTH_M:
        return None
    keys = np.floor(points[:, :2] / cell).astype(int)
    origin = keys.min(axis=0) - 1
    shape = tuple(keys.max(axis=0) - origin + 2)
    top = np.full(shape, -np.inf)
    rows, cols = (keys - origin).T
    np.maximum.at(top, (rows, cols), points[:, 2])
    wall = top >= low + RIM_FRACTION * (high - low)
    seen = np.isfinite(top)
    labels, count = ndimage.label(ndimage.binary_fill_holes(wall) & ~wall)
    sizes = np.bincount(labels.ravel(), minlength=count + 1)
    # A sampled floor leaves some cells empty (a turned 4 mm lattice in 5 mm cells): a piece
    # is seen where most of its cells hold points.
    seen_cells = np.bincount(labels[seen], minlength=count + 1)
    keep = (sizes * cell ** 2 >= MIN_HOLLOW_M2) & (seen_cells >= SEEN * sizes)
    keep[0] = False
    hollow = keep[labels]
    if not hollow.any():
        return None
    inside = hollow[rows, cols]
    floor = points[inside]
    facing_up = np.asarray(cloud.normals)[inside, 2] > 0.5
    floor_z = float(np.percentile((floor[facing_up] if facing_up.any() else floor)[:, 2], 10))
    if floor_z > high - MIN_DEPTH_M:
        return None
    centres = (np.argwhere(hollow) + origin + 0.5) * cell
    walls = points[points[:, 2] > floor_z + FLOOR_STEP_M, :2]
    return ContainerFloor(cloud.name, centres, cell, floor_z, high, _merged(walls))


@dataclass(frozen=True, eq=False)
class Footprint:
    """A held object's footprint in plan: its `centre` (x, y) [m], the unit direction of its
    long side, its `length` and `width` [m] (a disc `length` across where `round`), and the
    tool point's offset `grip` (x, y) [m] from its centre."""

    name: str
    centre: Vector
    axis: Vector
    length: float
    width: float
    round: bool
    grip: Vector

    def describe(self) -> str:
        """"120 x 46 mm", or "92 mm across" for a disc."""
        if self.round:
            return f"{1000 * self.length:.0f} mm across"
        return f"{1000 * self.length:.0f} x {1000 * self.width:.0f} mm"

    def distance(self, offsets: Vector) -> Vector:
        """The signed distance [m] of each plan offset (N x 2) from the footprint's centre to
        its outline (negative inside)."""
        if self.round:
            return np.asarray(np.linalg.norm(offsets, axis=1) - self.length / 2)
        across = np.array([-self.axis[1], self.axis[0]])
        du = np.abs(offsets @ self.axis) - self.length / 2
        dv = np.abs(offsets @ across) - self.width / 2
        return np.asarray(np.hypot(np.maximum(du, 0), np.maximum(dv, 0))
                          + np.minimum(np.maximum(du, dv), 0))


def footprint_of(name: str, points: Vector, grip: Vector | None = None) -> Footprint:
    """The footprint of the object whose cloud is `points` (N x 3) [m] as it is now, the tool
    `grip` (x, y) [m] from its centre (None: at it)."""
    rectangle = footprint(points)
    axis, centre = np.array(rectangle.long_axis), np.array(rectangle.centre)
    round_ = rectangle.round
    return Footprint(name, centre, axis, rectangle.length, rectangle.width, round_,
                     np.zeros(2) if grip is None else np.asarray(grip, dtype=float)[:2])


@dataclass(frozen=True)
class FreeSpot:
    """The chosen spot: where the footprint's centre goes (x, y) [m], the tool point above it
    (x, y) [m], its clearance [m], the objects already there and the free floor's area
    [m²]."""

    centre: tuple[float, float]
    tool: tuple[float, float]
    clearance: float
    already: tuple[str, ...]
    free_area: float

    def note(self, container: str) -> str:
        """How the point was chosen, for the evidence."""
        there = (f"{len(self.already)} object{'' if len(self.already) == 1 else 's'} already "
                 f"in '{container}' ({', '.join(self.already)})" if self.already
                 else f"'{container}' empty")
        x, y = (1000 * v for v in self.tool)
        return (f"free floor: {there}; spot ({x:.0f}, {y:.0f}) mm with "
                f"{1000 * self.clearance:.0f} mm clearance")


def already_there(floor: ContainerFloor, clouds: Mapping[str, Vector]) -> dict[str, Vector]:
    """The clouds (by name, N x 3) [m] of the objects already in the container."""
    return {name: points for name, points in sorted(clouds.items())
            if int(floor.over(points).sum()) >= INSIDE_POINTS}


def choose_spot(floor: ContainerFloor, held: Footprint, others: Mapping[str, Vector]
                ) -> FreeSpot:
    """The spot of `floor` for the footprint `held`, given the clouds (N x 3) [m] of every
    other object (`others`, by name; the held object and the container left out).

    Raises:
        NoFreeFloor: no spot fits (see the module docstring), with the free area.
    """
    inside = already_there(floor, others)
    objects = _merged(np.vstack([np.empty((0, 2)), *(p[:, :2] for p in inside.values())]))
    grid = _Grid(floor, _merged(np.vstack([floor.walls, objects])))
    from_walls = _Grid(floor, floor.walls).clearance(held)
    from_objects = _Grid(floor, objects, bounded=False).clearance(held)
    clearance = np.minimum(from_walls, from_objects)
    room = (from_walls >= WALL_MARGIN_M) & (from_objects >= MARGIN_M)
    tools = floor.cells + held.grip
    high = _merged(np.vstack([np.empty((0, 2)),
                              *(p[p[:, 2] > floor.rim_z, :2] for p in others.values())]))
    reach = _nearest(tools, high)
    fits = room & (reach >= HAND_REACH_M)
    if not fits.any():
        raise NoFreeFloor(floor.name, _refusal(floor, held, (from_walls, from_objects), reach,
                                               inside, grid.free_area))
    # The tight spots (against a wall or an object): of those, the one that leaves the
    # widest room for what comes next.
    tight = np.flatnonzero(fits & (clearance < MARGIN_M + 2 * floor.cell))
    candidates = tight if len(tight) else np.flatnonzero(fits)
    left = grid.room_left(held, floor.cells[candidates])
    # Ties go to the spot nearest where the tool holds the object now: the arm reaches
    # there already, and the carry is the shortest.
    here = held.centre + held.grip
    order = np.lexsort((floor.cells[candidates, 1], floor.cells[candidates, 0],
                        np.floor(np.linalg.norm(tools[candidates] - here, axis=1) / TIE_M),
                        -np.floor(left / ROOM_TIE_M)))
    k = int(candidates[order[0]])
    centre, tool = floor.cells[k], tools[k]
    return FreeSpot((float(centre[0]), float(centre[1])), (float(tool[0]), float(tool[1])),
                    float(clearance[k]), tuple(inside), grid.free_area)


def _refusal(floor: ContainerFloor, held: Footprint, clearances: tuple[Vector, Vector],
             reach: Vector, inside: Mapping[str, Vector], free_area: float) -> str:
    """Why no spot fits: the measured value against its limit."""
    walls, objects = clearances
    inner = walls >= WALL_MARGIN_M
    room = inner & (objects >= MARGIN_M)
    if not inner.any():
        limit = (f"the footprint clears the walls by at best {1000 * float(walls.max()):.1f} "
                 f"mm, less than the {1000 * WALL_MARGIN_M:.0f} mm margin")
    elif not room.any():
        limit = (f"the footprint clears what is there by at best "
                 f"{1000 * float(objects[inner].max()):.1f} mm, less than the "
                 f"{1000 * MARGIN_M:.0f} mm margin")
    else:
        limit = (f"where it fits, the open hand comes at best {1000 * float(reach[room].max()):.0f}"
                 f" mm from what rises above the rim, less than its {1000 * HAND_REACH_M:.0f} mm "
                 "reach")
    there = ", ".join(inside) or "nothing"
    return (f"no free floor left in '{floor.name}' for the {held.describe()} footprint of "
            f"'{held.name}': {limit}; {1e4 * free_area:.0f} cm² of its floor free, {there} "
            "already there")


class _Grid:
    """The hollow as a raster of its cells: free, or holding a wall's or an object's point;
    the distance [m] from each cell's centre to the nearest taken cell's centre."""

    def __init__(self, floor: ContainerFloor, taken: Vector, bounded: bool = True) -> None:
        self.floor = floor
        keys = np.floor(floor.cells / floor.cell).astype(int)
        self.origin = keys.min(axis=0) - 1
        self.index = keys - self.origin
        # Bounded: only the hollow's cells are free (the walls bound it); else every cell.
        free = np.full(tuple(self.index.max(axis=0) + 2), not bounded)
        free[tuple(self.index.T)] = True
        hit = np.floor(taken / floor.cell).astype(int) - self.origin
        hit = hit[((hit >= 0) & (hit < free.shape)).all(axis=1)]
        free[tuple(hit.T)] = False
        self.free, self.bounded = free, bounded
        self.free_area = float(free.sum()) * floor.cell ** 2
        # The taken point lies anywhere in its cell: half a cell nearer, at worst.
        self.distance = np.asarray(ndimage.distance_transform_edt(free)) * floor.cell \
            - floor.cell / 2

    def clearance(self, held: Footprint) -> Vector:
        """Per hollow cell, the clearance [m] of the footprint centred on it."""
        if held.round:
            return np.asarray(self.distance[tuple(self.index.T)] - held.length / 2)
        out = np.full(len(self.index), np.inf)
        padded = np.pad(self.distance, 1, constant_values=-np.inf if self.bounded else np.inf)
        for offset in _offsets(held, self.floor.cell):
            at = np.clip(self.index + offset + 1, 0, np.array(padded.shape) - 1)
            out = np.minimum(out, padded[tuple(at.T)])
        return out

    def room_left(self, held: Footprint, spots: Vector) -> Vector:
        """Per spot (M x 2) [m], the radius [m] of the widest free disc left on the floor
        with the footprint there."""
        cells = (np.argwhere(self.free) + self.origin + 0.5) * self.floor.cell
        now = self.distance[self.free]
        out = np.empty(len(spots))
        for k, spot in enumerate(spots):
            out[k] = float(np.minimum(now, held.distance(cells - spot)).max())
        return out


def _offsets(held: Footprint, cell: float) -> NDArray[np.int64]:
    """The cell offsets that cover a rectangle footprint centred on a cell (its outline and
    inside, at most a cell apart)."""
    across = np.array([-held.axis[1], held.axis[0]])
    u = np.linspace(-held.length / 2, held.length / 2, int(np.ceil(held.length / cell)) + 1)
    v = np.linspace(-held.width / 2, held.width / 2, int(np.ceil(held.width / cell)) + 1)
    grid = u[:, None, None] * held.axis + v[None, :, None] * across
    return np.unique(np.round(grid.reshape(-1, 2) / cell).astype(int), axis=0)


def _nearest(spots: Vector, points: Vector) -> Vector:
    """Per spot (M x 2), the plan distance [m] to the nearest of `points` (inf: none)."""
    if len(points) == 0:
        return np.full(len(spots), np.inf)
    distance, _ = cKDTree(points).query(spots)
    return np.asarray(distance, dtype=float)


def _merged(xy: Vector) -> Vector:
    """One point per `MERGE_M` plan cell (the first), in a stable order."""
    if len(xy) == 0:
        return np.empty((0, 2))
    _, first = np.unique(np.floor(xy / MERGE_M).astype(int), axis=0, return_index=True)
    return np.asarray(xy[np.sort(first)])
