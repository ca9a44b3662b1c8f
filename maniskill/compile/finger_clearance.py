"""A grasp's height over the table: the pads on the contacts, the fingers clear of the table.

A grasp's tool point (the pads' centres) goes on the contacts' midpoint. On an object lower
than the fingers are long, that puts the fingertips into the table: the pads reach
`end - middle` (20 mm on the R1-Lite) past the tool point along the approach. The grasp is
then raised, straight up, until the lowest corner of either pad is `clearance` above the
table, as long as the pads still cover `grip` of the object's height (a face is gripped
along its height, not at one point).

An object too low for that (a pen lying down, a wrench, a cable) is grasped with the
fingertips: the pads' lowest corner `touch` above the table, within the scene check's
margin of it, where they still cover `flat_grip` of the object and reach below its contacts
(a lying cylinder is held below its equator). A sheet pinched along its surface (both
contacts on a cloth's top, the pads closing across it) is held by the fold the pads gather,
which rises between them: the pads need only reach below its top, and they stop on two
layers of it where they pinch (`gathered_width`). The grasp says so (`touches_table`): the scene
check allows the fingers that near the table from the stage that reaches the grasp on, and
the backend stops the arm if they press on it harder than its force limit. Past that, no
grasp of this object from this direction holds it, and the compiler says so with the
heights.

What lies under the pads is cleared as the table is: a cup taken by its rim with bricks in
it (Task C's pour, seed 3) put the inner pad's lower end 1.3 mm below the top of a brick
leaning inside (3.0 mm from its box, margin 5 mm), and the scene check refused the grasp.
The grasp is raised until the pads' lowest corner keeps the check's keep (its margin and
its boxes' growth) and 6 mm over the highest point of any other object under their
footprint (`contents_floor`), as long as the raised pads still cover `grip` of the
object; past that only the table is cleared, and the scene check says what they meet.
"""

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.exceptions import CompileError
from maniskill.robot.geometry_spec import FingerPadSpec
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]

#: Fingertips at least this far above the table [m]: the scene check's 5 mm margin and 1 mm
#: more. Every millimetre counts on a short object: a Duplo brick's body is 19.2 mm high, and
#: the pads hold only what lies between their lowest corner and the studs.
FINGERTIP_CLEARANCE_M = 0.006
#: The raised pads still cover at least this much of the object's height [m].
PAD_GRIP_M = 0.010
#: A fingertip grasp puts the pads' lowest corner this far above the table [m]: within the
#: 5 mm margin, short of touching it (a precise stage misses by 2-5 mm; the backend's force
#: limit stops what presses on).
TOUCH_M = 0.002
#: ... and covers at least this much of the object's height [m], its lowest corner at least
#: this far below the contacts' height [m].
FLAT_GRIP_M = 0.004
BELOW_CONTACT_M = 0.001
#: The pads clear what lies under them (a cup's contents) by the scene check's keep and
#: this much more [m]: a precise stage may stop up to 5 mm short of its pose (at 1 mm more,
#: the pads came 2.4 mm from a brick in the cup, inside the 5 mm margin).
CONTENTS_EXTRA_M = 0.006


class PadsOffObject(CompileError):
    """A grasp whose pads, even with the fingertips just over the table, hold too little of
    the object: a failure of the task (exit code 2), not of its input."""

    def __init__(self, step: int, skill: str, covered_m: float, height_m: float,
                 touch_m: float, grip_m: float) -> None:
        self.step, self.skill, self.covered_m = step, skill, covered_m
        super().__init__(
            f"with the fingertips {1000 * touch_m:.0f} mm over the "
            f"table the pads cover {1000 * max(covered_m, 0.0):.1f} mm of the object's "
            f"{1000 * height_m:.1f} mm height up from below its contacts (need "
            f"{1000 * grip_m:.0f} mm)")


@dataclass(frozen=True, eq=False)
class GraspHeight:
    """Where a grasp's tool goes, and whether its fingers come within the scene check's
    margin of the table there (a fingertip grasp of a flat object)."""

    pose: Pose
    touches_table: bool = False


@dataclass(frozen=True)
class FingerClearance:
    """The finger pads' geometry and how far above the table they must stay."""

    pad: FingerPadSpec
    clearance_m: float = FINGERTIP_CLEARANCE_M
    grip_m: float = PAD_GRIP_M
    touch_m: float = TOUCH_M
    flat_grip_m: float = FLAT_GRIP_M

    def pad_corners(self, opening_m: float) -> Vector:
        """The 16 corners of both pads in the tool frame [m] at `opening_m` (8 x 2 x 3)."""
        pad = self.pad
        along = (pad.start - pad.middle, pad.end - pad.middle)
        inner = opening_m / 2.0
        corners = [[x, side * y, z]
                   for side in (1.0, -1.0)
                   for x in along
                   for y in (inner, inner + pad.thickness)
                   for z in (-pad.height / 2.0, pad.height / 2.0)]
        return np.array(corners)

    def grip_width(self, pose: Pose, opening_m: float, points: Vector) -> float | None:
        """The span [m] along the closing axis (the tool's y) of the object's `points`
        (N x 3) that lie between the pads of a grasp at `pose` opened `opening_m`: where the
        pads stop when they close (None: no point lies between them)."""
        pad = self.pad
        band = between_pads(pad, pose, opening_m, points)
        between = band[(band[:, 0] >= pad.start - pad.middle)
                       & (band[:, 0] <= pad.end - pad.middle)]
        return float(np.ptp(between[:, 1])) if len(between) else None

    def contents_floor(self, pose: Pose, opening_m: float, others: Sequence[Vector],
                       keep_m: float) -> float | None:
        """The height [m] the pads' lowest corner must clear at `pose` for what lies under
        them (what is in a cup the hand takes by its rim): the highest point of any of
        `others` (point sets, N x 3) within `keep_m` of the pads' footprint in plan and
        below their top, plus `keep_m` and `CONTENTS_EXTRA_M`; None where nothing lies there. A set
        reaching above the pads' top is beside them, not under: raising would not clear it."""
        corners = pose.position + self.pad_corners(opening_m) @ pose.rotation.T
        low, high = corners[:, :2].min(axis=0) - keep_m, corners[:, :2].max(axis=0) + keep_m
        top = float(corners[:, 2].max())
        floor = None
        for points in others:
            inside = points[np.all((points[:, :2] >= low) & (points[:, :2] <= high), axis=1)]
            if len(inside) and float(inside[:, 2].max()) < top:
                height = float(inside[:, 2].max()) + keep_m + CONTENTS_EXTRA_M
                floor = height if floor is None else max(floor, height)
        return floor

    def raised(self, pose: Pose, opening_m: float, table_height: float,
               object_heights: tuple[float, float], step: int, skill: str,
               gathers: bool = False, contents: float | None = None) -> GraspHeight:
        """`pose` raised straight up until the pads are `clearance_m` above the table, or,
        for an object too low for that, to a fingertip grasp `touch_m` above it (see the
        module docstring); the grasped object spans `object_heights` (lowest, highest z) [m];
        `gathers`: a sheet pinched along its surface, held by the fold the pads gather;
        `contents`: the height the pads must also clear where the raised pads still hold
        the object (`contents_floor`; where they would not, the table's raise alone, and
        the scene check says what they meet).

        Raises:
            PadsOffObject: not even a fingertip grasp covers `flat_grip_m` of the object
                below its contacts.
        """
        corners = pose.position + self.pad_corners(opening_m) @ pose.rotation.T
        lowest, highest = float(corners[:, 2].min()), float(corners[:, 2].max())
        low, high = object_heights
        if contents is not None and contents > table_height + self.clearance_m:
            lift = contents - lowest
            if lift > 0.0 and min(high, highest + lift) - max(low, lowest + lift) >= self.grip_m:
                return GraspHeight(_lifted(pose, lift))
        lift = table_height + self.clearance_m - lowest
        if lift <= 0.0:
            return GraspHeight(pose)
        if min(high, highest + lift) - max(low, lowest + lift) >= self.grip_m:
            return GraspHeight(_lifted(pose, lift))
        lift = table_height + self.touch_m - lowest
        covered = min(high, highest + lift) - max(low, lowest + lift)
        # The pads reach below the contacts: a cylinder lying down is held at its equator
        # and under, not squeezed from above it.
        reaches = lowest + lift <= float(pose.position[2]) - BELOW_CONTACT_M
        if (covered < self.flat_grip_m and not gathers) or not reaches:
            raise PadsOffObject(step, skill, covered if reaches else 0.0, high - low,
                                self.touch_m, self.flat_grip_m)
        return GraspHeight(_lifted(pose, lift), touches_table=True)


def gathered_width(points: Vector, centre: Vector, reach: float) -> float:
    """Where the pads stop on a sheet they pinch along its surface [m]: on the fold they
    gather, two layers of its thickness there: of the `points` (N x 3) [m] within `reach`
    [m] of `centre` in plan (the pads' span about the tool point; all of them where none
    is). Not the whole sheet's height: a cloth pinned down elsewhere bulges up there."""
    near = np.linalg.norm(points[:, :2] - np.asarray(centre, dtype=float)[:2], axis=1) <= reach
    local = points[near] if near.any() else points
    return 2.0 * float(np.ptp(local[:, 2]))


def pinches_along_surface(pose: Pose, normals: tuple[Vector | None, Vector | None]) -> bool:
    """Both contacts' normals lie across the closing axis (the tool's y) of a grasp at
    `pose`: the pads close along the surface, not onto two of its faces (a cloth lying flat,
    pinched on its top)."""
    closing = pose.rotation[:, 1]
    return all(n is not None and abs(float(np.dot(n, closing))) < 0.5 for n in normals)


def between_pads(pad: FingerPadSpec, pose: Pose, opening_m: float, points: Vector) -> Vector:
    """`points` (N x 3) [m] in the tool frame of a grasp at `pose` opened `opening_m`, those
    between the pads across the closing axis and within their height of it (M x 3), at any
    depth along the approach (the tool's x)."""
    local = (np.asarray(points, dtype=float) - pose.position) @ pose.rotation
    inside = (np.abs(local[:, 1]) <= opening_m / 2.0) & (np.abs(local[:, 2]) <= pad.height / 2.0)
    return np.asarray(local[inside])


def _lifted(pose: Pose, lift: float) -> Pose:
    return Pose(pose.frame, pose.reference, pose.position + np.array([0.0, 0.0, lift]),
                pose.rotation)
