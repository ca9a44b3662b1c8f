"""The point a keypoint is, among the points its query left: the candidates are ranked
(nearest their mean first; a centre before the face's points nearest it) and the first
whose normal passes the step's normal constraint is taken (`normal_constraint.py` says
which vector is checked against what, per label); if none passes the keypoint is
unresolved, with the best angle seen.
"""

import numpy as np
from numpy.typing import NDArray

from maniskill.perception.keypoint_description import KeypointQuery
from maniskill.perception.keypoint_records import KeypointUnresolved
from maniskill.perception.narrowed_points import NarrowedPoints
from maniskill.perception.normal_constraint import NormalConstraint

Vector = NDArray[np.float64]

#: The parts whose point is a centre, not a point of the surface: the mean of the points
#: (`centre`), or the middle of their outline in plan (`centre_line`).
CENTRES = frozenset({"centre", "centre_line"})


def ranked_candidates(query: KeypointQuery, state: NarrowedPoints) -> tuple[Vector, Vector]:
    """The points the keypoint may be and their normals (a zero row: none), best first:
    the cloud points nearest their mean; a face's centre (with its mean normal) before
    them, or a centre line's (the middle of the outline in plan); an opening's centre
    alone (it faces up, on no surface)."""
    points, normals = state.points, state.normals
    mean = points.mean(axis=0)
    if "opening" in query.parts:
        mean[2] = points[:, 2].max()
        return mean[None, :], np.array([[0.0, 0.0, 1.0]])
    if "centre_line" in query.parts:
        # Midway between its edges in plan, not the mean of its points: a cloth with a
        # flap lifted piles its points up at the hand (the middle of the box around a
        # symmetric outline is its centre, whichever way it lies).
        mean[:2] = 0.5 * (points[:, :2].min(axis=0) + points[:, :2].max(axis=0))
    order = np.argsort(np.linalg.norm(points - mean, axis=1), kind="stable")
    if not CENTRES & set(query.parts):
        return points[order], normals[order]
    # A face's centre, with the face's mean normal (a side face's, a top's).
    facing = normals.mean(axis=0)
    length = float(np.linalg.norm(facing))
    facing = facing / length if length > 0.5 else np.array([0.0, 0.0, 1.0])
    return np.vstack([mean, points[order]]), np.vstack([facing, normals[order]])


def choose_candidate(label: str, normals: Vector, constraint: NormalConstraint
                     ) -> tuple[int, float | None]:
    """The first candidate whose vector (its normal; a closing line) passes `constraint`
    and its angle [deg] (None: the constraint does not apply to `label`, the first one).

    Raises:
        KeypointUnresolved: no candidate's vector passes, with the best angle seen.
    """
    if not constraint.applies_to(label):
        return 0, None
    angles, excess = constraint.measure(label, normals)
    passing = np.flatnonzero(excess <= 0.0)
    if len(passing):
        return int(passing[0]), float(angles[passing[0]])
    seen = "none has one" if np.isnan(excess).all() else \
        f"best {angles[int(np.nanargmin(excess))]:.1f}°"
    raise KeypointUnresolved(label, f"no candidate's {constraint.describe(label)} ({seen})")
