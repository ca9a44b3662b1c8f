"""Whether a finger coming down from above can reach a contact: the column where the finger
would stand, just outside the surface along the contact's normal, holds none of the object
above the contact.

A top-down grasp puts a finger beside each contact, its pad against the surface. Where
something of the object overhangs that spot, the finger lands on it instead: the inner face
of a mug handle's outer bar lies under the handle's top bar (seen: the finger stopped on the
bar, 24 mm above the contacts, and the jaws closed on nothing); so does the underside of a
strongly flared wall. The finger's centre stands `FINGER_OUT_M` out from the contact (half
the pad's 8 mm thickness and 4 mm of play: at 6 mm, 4 mm round, the column caught the
flared wall's own upper rows a few millimetres out, and the blue bowl's rim pinch of layout
seed 1 found no level closing line); any point of the object within `FINGER_RADIUS_M` of
that column in plan and more than `ABOVE_M` above the contact blocks it.

Room is a face's, not a point's: the top row of the handle bar's inner face has nothing
above it, but the finger would slide down into the loop from there. A contact has room
where it and most of the points of its face around it (within `FACE_M`, their normals
within `FACE_COS` of its own) do.

**Room among other objects** (`room_among`) is the same question asked of what stands
around: the finger goes `FINGER_BELOW_M` below its contact (the pad's lower half), so no
point of another object may lie within `FINGER_SPAN_M` of its column in plan (the pad's
half-diagonal and the scene margin) above that. A rim pinch puts a finger on each face of
the wall, so a rim's contact asks it of the column across the wall too: in Task C the
cup's rim pinch farthest from the robot put its inner finger on the blue brick leaning
inside (2 to 3 mm from it, the compile refused the grasp on both arms).
"""

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

Vector = NDArray[np.float64]
Mask = NDArray[np.bool_]

#: The finger's centre stands this far out from the contact along its normal [m].
FINGER_OUT_M = 0.008
#: An object point this near the finger's column in plan [m] blocks it ...
FINGER_RADIUS_M = 0.003
#: ... when it lies this much above the contact [m] (not the contact's own row).
ABOVE_M = 0.002
#: A contact's face: the points within this [m] of it whose normals are within this
#: (cosine) of its own; at least `FACE_SHARE` of them must have room.
FACE_M = 0.015
FACE_COS = 0.9
FACE_SHARE = 0.5
#: A finger reaches this far below its contact: the lower half of the R1-Lite's 40 mm pad [m].
FINGER_BELOW_M = 0.020
#: Another object's point this near a finger's column in plan blocks it: the half-diagonal
#: of the pad's 20 x 8 mm face and the scene check's 5 mm margin [m].
FINGER_SPAN_M = 0.016
#: The scene check's margin, kept below the finger too [m].
CLEAR_BELOW_M = 0.005
#: How far across a rim the other face's finger stands: a wall of up to 4 mm [m].
ACROSS_WALL_M = 0.004
#: No point farther than this from a contact in plan can block its fingers [m].
FINGER_REACH_M = FINGER_OUT_M + ACROSS_WALL_M + FINGER_SPAN_M


def finger_room(object_points: Vector, points: Vector, normals: Vector) -> Mask:
    """Per contact (`points`, N x 3, with `normals`), whether a finger coming straight
    down beside it meets none of `object_points` (M x 3) [m] above it."""
    contacts = np.asarray(points, dtype=float)
    if len(contacts) == 0:
        return np.zeros(0, dtype=bool)
    outward = np.asarray(normals, dtype=float)[:, :2]
    length = np.linalg.norm(outward, axis=1)
    # A point that faces straight up (a top, a rim) has no side to step out from.
    step = np.where(length[:, None] > 1e-6, outward / np.maximum(length, 1e-9)[:, None], 0.0)
    columns = contacts[:, :2] + FINGER_OUT_M * step
    cloud = np.asarray(object_points, dtype=float)
    near = cKDTree(columns).sparse_distance_matrix(cKDTree(cloud[:, :2]), FINGER_RADIUS_M,
                                                   output_type="ndarray")
    column, point = near["i"], near["j"]
    above = cloud[point, 2] > contacts[column, 2] + ABOVE_M
    room = np.bincount(column[above], minlength=len(contacts)) == 0
    # Each contact's face: itself and the pairs within FACE_M whose normals agree, counted
    # in both directions (a loop over thousands of contacts took seconds on a cone).
    unit = np.asarray(normals, dtype=float)
    pairs = cKDTree(contacts).query_pairs(FACE_M, output_type="ndarray")
    first, second = pairs[:, 0], pairs[:, 1]
    agree = np.einsum("ij,ij->i", unit[first], unit[second]) >= FACE_COS
    first, second = first[agree], second[agree]
    around = np.concatenate([first, second, np.arange(len(contacts))])
    beside = np.concatenate([second, first, np.arange(len(contacts))])
    total = np.bincount(around, minlength=len(contacts))
    with_room = np.bincount(around, weights=room[beside].astype(float), minlength=len(contacts))
    return np.asarray(room & (with_room / total >= FACE_SHARE))


def room_among(surroundings: Vector, points: Vector, normals: Vector,
               across_wall: bool = False) -> Mask:
    """Per contact (`points`, N x 3, with `normals`), whether a finger coming down beside
    it stays clear of `surroundings` (M x 3: the points of every other object) [m]; with
    `across_wall`, the finger on the wall's other face too (see the module docstring)."""
    contacts = np.asarray(points, dtype=float)
    others = np.asarray(surroundings, dtype=float).reshape(-1, 3)
    if len(contacts) == 0 or len(others) == 0:
        return np.ones(len(contacts), dtype=bool)
    outward = np.asarray(normals, dtype=float)[:, :2]
    length = np.linalg.norm(outward, axis=1)
    step = np.where(length[:, None] > 1e-6, outward / np.maximum(length, 1e-9)[:, None], 0.0)
    sides = [FINGER_OUT_M * step]
    if across_wall:
        sides.append(-(FINGER_OUT_M + ACROSS_WALL_M) * step)
    floor = contacts[:, 2] - FINGER_BELOW_M - CLEAR_BELOW_M
    tree = cKDTree(others[:, :2])
    room = np.ones(len(contacts), dtype=bool)
    for side in sides:
        near = cKDTree(contacts[:, :2] + side).sparse_distance_matrix(
            tree, FINGER_SPAN_M, output_type="ndarray")
        column, point = near["i"], near["j"]
        blocked = column[others[point, 2] > floor[column]]
        room[blocked] = False
    return room
