"""A keypoint placed by an earlier one: under it (the nearest point below in plan), on its
section (across a wall's thickness), two finger-widths farther in (toward the part's centre,
on the same surface: a pinch of a cloth lying flat), or opposite it (the antipodal point:
along its inward normal, or across the centre line of a round part, on the level line
through it).
"""

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.geometry.footprint_rectangle import ROUND
from maniskill.perception.narrowed_points import NarrowedPoints, slab
from maniskill.perception.object_parts import footprint_extents

Vector = NDArray[np.float64]

#: Two grasp contacts closer than this [m] are one point: no pinch.
MIN_SPAN_M = 0.002
#: A pinch's second contact (under the first, or across a wall) lies within this of it [m].
PINCH_REACH_M = 0.02
#: "Two finger-widths farther in": at least this far [m] beyond the reference toward the
#: part's centre, two pads' widths of cloth for the pads to gather between them (one pad's
#: width, 20 mm, gathered too little on the towel: its pinch slipped as it was lifted).
GATHER_M = 0.04


def refer(kind: str, reference: GroundedKeypoint, state: NarrowedPoints, centre: Vector,
          same_height: bool) -> None:
    if same_height:
        near = np.abs(state.points[:, 2] - reference.position[2]) <= 0.004
        if near.any():
            state.keep("at the same height", near)
    points = state.points
    if kind == "inward":
        _inward(reference, state, centre)
        return
    if kind in ("under", "same_section"):
        # Under it: the nearest point below in plan; on the same section (a wall's
        # other face): the nearest point in space, across the wall's thickness.
        offset = np.linalg.norm((points - reference.position)[:, :2 if kind == "under"
                                                               else 3], axis=1)
        normal = reference.normal
        if kind == "same_section" and normal is not None:
            # Straight across the wall: the nearest to the line through the reference
            # along its normal. The nearest point in space may lie a sample's spacing
            # aside, and across a 4 mm wall that turns the closing axis by 45 degrees.
            relative = points - reference.position
            unit = np.asarray(normal, dtype=float) / float(np.linalg.norm(normal))
            lateral = np.linalg.norm(relative - np.outer(relative @ unit, unit), axis=1)
            across = np.linalg.norm(relative, axis=1)
            others = (across <= PINCH_REACH_M) & (across > MIN_SPAN_M)
            if not others.any():
                raise ValueError("beside the reference but the reference itself (one layer)")
            state.keep("on the same section", others & slab(np.where(others, lateral,
                                                                      np.inf), True))
            return
        below = points[:, 2] < reference.position[2] - MIN_SPAN_M
        # Within a pinch's reach of it: under it in plan, or across a wall.
        others = (offset <= PINCH_REACH_M) & (below if kind == "under"
                                               else offset > MIN_SPAN_M)
        if not others.any():
            raise ValueError(f"{'under' if kind == 'under' else 'beside'} the reference "
                             "but the reference itself (one layer)")
        state.keep("under it" if kind == "under" else "on the same section",
                   others & slab(np.where(others, offset, np.inf), True))
        return
    # Opposite: the antipodal point. Along the reference's inward normal, among points
    # whose normal faces the other way (a beak or a wrench's head beside the line
    # does not count); without a normal, or on a round part, across its centre line (a
    # cone's or a cup's wall is a polygon whose faces' normals miss the axis).
    length, width = footprint_extents(state.points)
    round_part = width >= ROUND * length
    if round_part:
        # The axis at the reference's height: a snout or a handle lower down does not
        # pull it aside.
        level = np.abs(state.points[:, 2] - reference.position[2]) <= PINCH_REACH_M / 4
        if int(level.sum()) >= 3:
            centre = np.asarray(np.median(state.points[level, :2], axis=0))
    direction = centre - reference.position[:2]
    normal = reference.normal
    if normal is not None and float(np.linalg.norm(normal[:2])) > 0.3:
        if not round_part:
            direction = -np.asarray(normal[:2])
        # In plan: high on a sphere the point level with the reference faces up as much
        # as back, and is still the one across from it.
        level = state.normals[:, :2]
        sideways = np.linalg.norm(level, axis=1)
        inward = np.asarray(normal[:2]) / float(np.linalg.norm(normal[:2]))
        facing = np.where(sideways > 0.3, (level @ inward) / np.maximum(sideways, 1e-9),
                          1.0)
        if (facing < -0.5).any():
            state.keep("facing the other way", facing < -0.5)
    if float(np.linalg.norm(direction)) < 1e-6:
        direction = -reference.position[:2]
    direction = direction / float(np.linalg.norm(direction))
    relative = state.points[:, :2] - reference.position[:2]
    along = relative @ direction
    # Off the level line through the reference: sideways, and in height (a pair at two
    # heights would tilt the closing axis).
    lateral = np.hypot(relative @ np.array([-direction[1], direction[0]]),
                       state.points[:, 2] - reference.position[2])
    ahead = along > 0.0
    if not ahead.any():
        raise ValueError("across from the reference")
    state.keep("across from the reference", ahead & (lateral <= lateral[ahead].min() + 0.003))
    beyond = (state.points[:, :2] - reference.position[:2]) @ direction
    state.keep("the farthest across", slab(beyond, False))


def _inward(reference: GroundedKeypoint, state: NarrowedPoints, centre: Vector) -> None:
    """The point two finger-widths farther in than the reference: of the points at least
    `GATHER_M` beyond it on the line from it to the part's centre (in plan) and within 45
    degrees of that line, the nearest to the reference. From the middle of a side, that is
    straight in across the side (a pinch along a cloth's diagonal gathered nothing). A flat
    cloth has no second layer to pinch; its top, pinched between two pads that close on the
    table, bunches up between them."""
    toward = np.asarray(centre, dtype=float) - reference.position[:2]
    length = float(np.linalg.norm(toward))
    if length < GATHER_M:
        raise ValueError(f"farther in than the reference: it lies {1000 * length:.0f} mm "
                         "from the part's centre")
    unit = toward / length
    relative = state.points[:, :2] - reference.position[:2]
    along = relative @ unit
    lateral = np.abs(relative @ np.array([-unit[1], unit[0]]))
    state.keep(f"at least {1000 * GATHER_M:.0f} mm farther in",
               (along >= GATHER_M) & (lateral <= along))
    distance = np.linalg.norm(state.points[:, :2] - reference.position[:2], axis=1)
    state.keep("the nearest that far in", slab(distance, True))
