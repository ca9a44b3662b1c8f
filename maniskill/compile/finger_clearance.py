"""A grasp's height over the table: the pads on the contacts, the fingers clear of the table.

A grasp's tool point (the pads' centres) goes on the contacts' midpoint. On an object lower
than the fingers are long, that puts the fingertips into the table: the pads reach
`end - middle` (20 mm on the R1-Lite) past the tool point along the approach. The grasp is
then raised, straight up, until the lowest corner of either pad is `clearance` above the
table, as long as the pads still cover `grip` of the object's height (a face is gripped
along its height, not at one point); past that, no grasp of this object from this direction
holds it, and the compiler says so with the heights.
"""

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


class PadsOffObject(CompileError):
    """A grasp whose pads, kept clear of the table, cover too little of the object: a
    failure of the task (exit code 2), not of its input."""

    def __init__(self, step: int, skill: str, covered_m: float, height_m: float,
                 clearance_m: float, grip_m: float) -> None:
        self.step, self.skill, self.covered_m = step, skill, covered_m
        super().__init__(
            f"step {step} ({skill}): with the fingers {1000 * clearance_m:.0f} mm clear of the "
            f"table the pads cover {1000 * max(covered_m, 0.0):.1f} mm of the object's "
            f"{1000 * height_m:.1f} mm height (need {1000 * grip_m:.0f} mm)")


@dataclass(frozen=True)
class FingerClearance:
    """The finger pads' geometry and how far above the table they must stay."""

    pad: FingerPadSpec
    clearance_m: float = FINGERTIP_CLEARANCE_M
    grip_m: float = PAD_GRIP_M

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

    def raised(self, pose: Pose, opening_m: float, table_height: float,
               object_heights: tuple[float, float], step: int, skill: str) -> Pose:
        """`pose` raised straight up until the pads are `clearance_m` above the table; the
        grasped object spans `object_heights` (lowest, highest z) [m].

        Raises:
            PadsOffObject: raised that far, the pads cover less than `grip_m` of the object.
        """
        corners = pose.position + self.pad_corners(opening_m) @ pose.rotation.T
        lowest = float(corners[:, 2].min())
        lift = table_height + self.clearance_m - lowest
        if lift <= 0.0:
            return pose
        low, high = object_heights
        covered = min(high, float(corners[:, 2].max()) + lift) - max(low, lowest + lift)
        if covered < self.grip_m:
            raise PadsOffObject(step, skill, covered, high - low, self.clearance_m, self.grip_m)
        return Pose(pose.frame, pose.reference, pose.position + np.array([0.0, 0.0, lift]),
                    pose.rotation)
