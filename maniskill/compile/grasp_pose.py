"""A parallel-jaw grasp's 6-DoF tool pose from two contact points and a normal class.

The tool frame (the robot's tool-centre point): x is the approach direction, y
the closing axis (from one finger to the other), z = cross(x, y). The tool centre is
the contacts' midpoint and the closing axis their line; the approach is
perpendicular to it, chosen by the contract's normal class: `upright` from
above, `horizontal` from the side (level, toward the object from `origin`, the
shoulder of the arm that grasps), an angle `range` tilted between the two,
`none` from above. Each grasp has a 180-degree twin about the approach axis;
both are returned.

Why from the shoulder and not from the robot's middle: the R1-Lite's folded
arms reach a level tool near the table only when it points across the body,
away from the shoulder (docs/compiler.md, "Side grasps"); a side grasp whose
contacts lie on the line from the robot (nearest and farthest points) is then
approached from the arm's own side.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.exceptions import CompileError
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]

_DOWN = np.array([0.0, 0.0, -1.0])


class NoApproach(CompileError):
    """No approach of the contract's normal class is perpendicular to the contacts' line
    (a side grasp whose contacts lie on the line from the shoulder): the grounded contacts
    cannot be grasped that way, a failure of the task (exit code 2), not bad input."""

    exit_code = 2


@dataclass(frozen=True, eq=False)
class GraspPose:
    """The two tool poses of one grasp (flips of each other) and the contacts' distance [m]."""

    poses: tuple[Pose, Pose]
    contact_distance_m: float


def _unit(v: Vector, what: str) -> Vector:
    norm = float(np.linalg.norm(v))
    if not np.isfinite(norm) or norm < 1e-9:
        raise CompileError(f"{what} has no direction (length {norm:g})")
    return v / norm


def approach_direction(
    closing: Vector,
    centre: Vector,
    constraint: str,
    range_deg: tuple[float, float] | None,
    reference: str | None,
    origin: Vector | None = None,
    lean_side: float = 1.0,
) -> Vector:
    """The approach direction, perpendicular to `closing`, for a normal class; level
    approaches point from `origin` [m] (default: base_link's origin) toward `centre`; a
    `range` approach leans across the closing axis toward the side `origin` sees the
    object from, or, with `lean_side` -1, the other way.

    Raises:
        NoApproach: no approach of that class is perpendicular to the closing axis
            (e.g. a top-down grasp whose contacts lie one above the other).
    """
    start = np.zeros(3) if origin is None else np.asarray(origin, dtype=float)
    horizontal = _unit(
        np.array([centre[0] - start[0], centre[1] - start[1], 0.0]), "the direction to the object"
    )
    if constraint == "horizontal":
        wanted = horizontal
    elif constraint == "range" and range_deg is not None:
        # The approach makes the middle of the range with world_z (or with the xy plane),
        # leaning across the closing axis: a lean along it would be removed below, and
        # the angle with it (a rim pinch leaning 30 deg came to 26; one whose closing axis
        # points at the shoulder, to 4).
        angle = np.radians(sum(range_deg) / 2.0)
        if reference == "world_xy":
            angle = np.pi / 2.0 - angle
        across = horizontal - float(np.dot(horizontal, closing)) * closing
        across[2] = 0.0
        if float(np.linalg.norm(across)) < 1e-6:  # the shoulder on the closing axis' line
            across = np.cross([0.0, 0.0, 1.0], closing)
        if float(np.linalg.norm(across)) > 1e-6:
            horizontal = lean_side * across / float(np.linalg.norm(across))
        wanted = np.cos(angle) * _DOWN + np.sin(angle) * horizontal
    else:  # upright, none
        wanted = _DOWN
    approach = wanted - float(np.dot(wanted, closing)) * closing
    norm = float(np.linalg.norm(approach))
    if norm < 0.2:
        raise NoApproach(
            f"a {constraint} approach is not perpendicular to the contacts' line "
            f"(only {norm:.2f} of it is left after removing the closing axis)"
        )
    return approach / norm


def grasp_pose(
    left: Vector,
    right: Vector,
    constraint: str,
    range_deg: tuple[float, float] | None = None,
    reference: str | None = None,
    origin: Vector | None = None,
    lean_side: float = 1.0,
) -> GraspPose:
    """The tool poses grasping between contacts `left` and `right` [m], in base_link,
    approached from `origin`, a range approach leaning to `lean_side` (see
    `approach_direction`).

    Raises:
        CompileError: the contacts coincide, or no approach of the class fits.
    """
    left, right = np.asarray(left, dtype=float), np.asarray(right, dtype=float)
    closing = _unit(right - left, "the line between the two contacts")
    centre = (left + right) / 2.0
    x = approach_direction(closing, centre, constraint, range_deg, reference, origin,
                           lean_side)
    y = closing
    rotation = np.column_stack([x, y, np.cross(x, y)])
    flipped = np.column_stack([x, -y, np.cross(x, -y)])
    return GraspPose(
        (Pose("tcp", "base_link", centre, rotation), Pose("tcp", "base_link", centre, flipped)),
        float(np.linalg.norm(right - left)),
    )
