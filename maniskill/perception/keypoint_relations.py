"""A keypoint query's relations applied to its part's points, in order: heights (a fraction
of the object's, mid-height, below the rim, the middle of its length), the inner or outer
face, the long side of a grasp across the long axis; then either a reference, which alone
places the point (`keypoint_reference`), or the extremes (nearest or farthest from the
robot, left, right, nearest the target: the slab of points nearest each,
`narrowed_points.slab`), widest or narrowest, and back to the row nearest the height asked
for or to where a side is upright.
"""

from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_candidates import CENTRES
from maniskill.perception.keypoint_description import KeypointQuery
from maniskill.perception.keypoint_reference import refer
from maniskill.perception.narrowed_points import REGIONS, NarrowedPoints, slab
from maniskill.perception.object_parts import (
    heights,
    is_elongated,
    outline_sides,
    principal_axis,
)

Vector = NDArray[np.float64]

#: A height filter keeps points within this fraction of the object's height (at least 3 mm).
HEIGHT_BAND = 0.06
#: "One side": the points whose normal is within this (of its z, a sine) of the most level.
LEVEL_BAND = 0.15
#: Points within this [m] of the row nearest a wanted height are on that row.
ROW_M = 0.002
#: "The left side": the points whose normal faces left within this much (cosine) of the
#: one facing it most.
FACING_BAND = 0.1


#: The halves (relation, in words, whether it is the side of the lower score): left and
#: right by y (the robot's left is +y), near and far by the distance from the robot.
HALVES = (("left_half", "on its left half", False), ("right_half", "on its right half", True),
          ("near_half", "on its half nearest the robot", True),
          ("far_half", "on its half farthest from the robot", False))


def _half(cloud: ColouredCloud, name: str, lower: bool) -> NDArray[np.bool_]:
    """The points of `cloud` on one side of a line through its middle (its points' median
    in plan): across y for left and right, across the distance from the robot for near and
    far."""
    xy = cloud.points[:, :2]
    middle = axis_centre(cloud)
    if name in ("left_half", "right_half"):
        score, split = xy[:, 1], float(middle[1])
    else:
        score, split = np.linalg.norm(xy, axis=1), float(np.linalg.norm(middle))
    return np.asarray(score <= split if lower else score >= split)


def axis_centre(cloud: ColouredCloud) -> Vector:
    return np.asarray(np.median(cloud.points[:, :2], axis=0))


def relate(query: KeypointQuery, state: NarrowedPoints, others: Mapping[str, ColouredCloud],
           done: Mapping[str, GroundedKeypoint]) -> None:
    relations = query.relations
    whole = state.cloud
    h = heights(whole)[state.index]
    height = whole.points[:, 2].max() - whole.points[:, 2].min()
    band = max(HEIGHT_BAND * height, 0.003)
    wanted = query.height if query.height is not None else (
        0.5 if "mid_height" in relations else None)
    if wanted is not None:
        state.keep(f"at {wanted:.2f} of its height", np.abs(h - wanted * height) <= band)
    if "below_rim" in relations:
        state.keep("below the rim", heights(whole)[state.index] < 0.85 * height,
                   optional=True)
    if "middle_of_length" in relations:
        axis = principal_axis(whole.points)
        along = (state.points - whole.points.mean(axis=0)) @ axis
        length = float(np.ptp(whole.points @ axis))
        state.keep("at the middle of its length", np.abs(along) <= 0.1 * length)
    for name, said, lower in HALVES:
        if name in relations:
            state.keep(said, _half(whole, name, lower)[state.index])
    # Across the part, not the whole object: a head may sit off its body's axis.
    centre = axis_centre(state.sub())
    if relations & {"inside", "outside"}:
        radial = state.points[:, :2] - centre
        facing = np.einsum("ij,ij->i", state.normals[:, :2], radial)
        inside = "inside" in relations
        state.keep("the inner face" if inside else "the outer face",
                   facing < 0 if inside else facing > 0)
    if "across_long_axis" in relations:
        long_side(state, first=query.reference is None)
    reference = None if query.reference is None else done.get(query.reference[1])
    if reference is not None and query.reference is not None:
        refer(query.reference[0], reference, state, centre,
                    same_height="same_height" in relations)
        return
    for name, said, lowest in (("nearest_robot", "nearest the robot", True),
                               ("farthest_robot", "farthest from the robot", False),
                               ("left", "farthest to the left", False),
                               ("right", "farthest to the right", True)):
        if name in relations and name in ("left", "right") and "side" in query.parts:
            side_facing(state, 1.0 if name == "left" else -1.0)
            continue
        if (name in relations and name.endswith("robot") and "edge" in query.parts
                and outline_side(state, lowest)):
            continue
        if name in relations:
            # The robot stands at base_link's origin; its left is +y.
            score = (state.points[:, 1] if name in ("left", "right")
                     else np.linalg.norm(state.points[:, :2], axis=1))
            state.keep(said, slab(score, lowest))
            # The extreme of a wall is its outer face: the slab holds both of a thin
            # wall's faces, and the inner one would pinch the wall, not the object (nor
            # would the end face of a segment of a polygonal wall, facing sideways).
            outward = (np.array([0.0, 1.0 if name == "left" else -1.0, 0.0])
                       if name in ("left", "right") else
                       np.array([*(state.points[:, :2].mean(axis=0)
                                   * (-1.0 if lowest else 1.0)), 0.0]))
            length = max(float(np.linalg.norm(outward)), 1e-9)
            facing = state.normals @ (outward / length) > 0.5
            if facing.any() and not facing.all():  # a preference: a top has no such face
                state.keep("on its outer face", facing)
    if "nearest_target" in relations and "target" in others:
        toward = axis_centre(others["target"])
        state.keep("nearest the target", slab(
            np.linalg.norm(state.points[:, :2] - toward, axis=1), True))
    if relations & {"widest", "narrowest"}:
        z, axis = state.points[:, 2], principal_axis(state.points)[:2]
        slices = np.round((z - z.min()) / 0.005).astype(int)
        widths = {s: float(np.ptp(state.points[slices == s, :2] @ axis))
                  for s in set(slices.tolist())}
        pick = (max if "widest" in relations else min)(widths, key=lambda s: widths[s])
        state.keep("where it is widest" if "widest" in relations else
                   "where it is narrowest", slices == pick)
    if wanted is not None:
        # The band let a relation run to its edge (on a sloping wall, the nearest point
        # of the band is its bottom): back to the row nearest the height asked for.
        off = np.abs(heights(whole)[state.index] - wanted * height)
        state.keep("nearest that height", off <= off.min() + ROW_M)
    elif "side" in query.parts and not any(p not in (*REGIONS, "side", *CENTRES)
                                           for p in query.parts):
        # "A point on one side": where the side is upright (a lying rope's or pen's
        # equator), not where it curves under toward the table or over toward the top.
        level = np.abs(state.normals[:, 2])
        state.keep("where its side is upright", level <= level.min() + LEVEL_BAND)


def outline_side(state: NarrowedPoints, nearest: bool) -> bool:
    """"The edge nearest the robot": the whole side of the outline nearest (or farthest
    from) the robot, by its points' mean distance, not the one point nearest it (on a
    towel lying at a slant, its corner). False where the outline has no sides (a round
    part): the extreme point is then taken as for any part."""
    kept = [side[state.index] for side in outline_sides(state.cloud)]
    kept = [side for side in kept if side.any()]
    if not kept:
        return False
    distance = [float(np.linalg.norm(state.points[side, :2], axis=1).mean()) for side in kept]
    pick = int(np.argmin(distance) if nearest else np.argmax(distance))
    state.keep("the side nearest the robot" if nearest else "the side farthest from the robot",
               kept[pick])
    return True


def side_facing(state: NarrowedPoints, sign: float) -> None:
    """"The left side of the handle": the face that looks most that way, not the points
    farthest that way (on a yawed handle, its end). On an elongated part, its side is a
    long face: never an end, even where the part points left."""
    part = state.sub()
    if is_elongated(part):
        axis = principal_axis(part.points)
        state.keep("along its length", np.abs(state.normals @ axis) < 0.5, optional=True)
    facing = sign * state.normals[:, 1]
    state.keep("the side facing left" if sign > 0 else "the side facing right",
               facing >= facing.max() - FACING_BAND)


def long_side(state: NarrowedPoints, first: bool) -> None:
    """A grasp across the long axis: the faces along the length (normals along the
    footprint's short axis); the first contact takes the one on the robot's left, or,
    where the object points to the left, the one facing the robot."""
    axis = principal_axis(state.cloud.points)  # the whole object's length
    short = np.array([-axis[1], axis[0], 0.0])
    along_short = state.normals @ short
    state.keep("along its length", np.abs(along_short) > 0.7)
    if not first:
        return
    sign = 1.0 if short[1] >= 0 else -1.0
    if abs(short[1]) < 0.3:  # the long axis runs left to right: the face toward the robot
        toward = -np.mean(state.points[:, :2], axis=0)
        sign = 1.0 if float(np.dot(short[:2], toward)) >= 0 else -1.0
    state.keep("the long side on the left" if abs(short[1]) >= 0.3 else
               "the long side facing the robot", sign * (state.normals @ short) > 0.7)
    # The face itself, not a stud's or a rib's side set back from it.
    state.keep("its outermost face", slab(sign * (state.points @ short), False))
