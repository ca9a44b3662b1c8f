"""A grasp backed off along its approach until the palm keeps clear of the grasped object.

The pads reach 20 mm past the tool point along the approach, the palm stops `palm_m` short
of it (37 mm on the R1-Lite: the gripper link's face; the wrist link is a little further).
A grasp whose contacts lie deeper in the object than that (a mug taken by its handle, whose
body reaches up beside it; a bottle taken from the side at its axis) would put the palm or
the wrist into the object. The scene check refuses that (the palm may not come within its
margin of an object, and obstacle boxes are grown), so the grasp is backed off straight
along the approach, away from the object, until the object's box (its footprint's rectangle
over its height) stops `keep_m` short of the palm: the scene check's margin and inflation.
The pads still hold the object as long as they overlap `grip_m` of it along the approach,
between them (the object's points within the pads' height of the closing line and inside
the opening); past that, the grasp cannot be made from this direction and the compiler says
so with the distances.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.finger_clearance import between_pads
from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.compile.hand_links import FINGER_LINKS, HAND_LINKS
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.compile.scene_obstacles import object_box
from maniskill.exceptions import CompileError
from maniskill.robot.geometry_spec import FingerPadSpec
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from maniskill.robot.scene_geometry import ObstacleBox

Vector = NDArray[np.float64]

#: The backed-off pads still overlap at least this much [m] of the object between them,
#: along the approach (the finger clearance's grip).
PALM_GRIP_M = 0.010


class PalmOnObject(CompileError):
    """A grasp whose palm would enter the grasped object unless it backed off further than
    the pads reach: a failure of the task (exit code 2), not of its input."""

    def __init__(self, step: int, skill: str, needed_m: float, covered_m: float,
                 grip_m: float) -> None:
        self.step, self.skill, self.needed_m = step, skill, needed_m
        super().__init__(
            f"the palm comes within the scene margin of the grasped object unless the grasp "
            f"backs off {1000 * needed_m:.1f} mm along its approach; there the pads overlap "
            f"{1000 * max(covered_m, 0.0):.1f} mm of it (need {1000 * grip_m:.0f} mm)")


def palm_distance(model: RobotModel, arm: str) -> float:
    """How far back from the tool point, along the approach, the hand's nearest shape other
    than the fingers is [m]: measured on the model's collision shapes, the tool pointing
    down over a slab well below it."""
    q = model.home
    tool = model.tcp_pose(q, arm)
    depth = 0.3  # the slab's top under the tool point [m]
    approach = tool.rotation[:, 0]
    slab = ObstacleBox("slab", tool.position + (depth + 0.05) * approach,
                       np.array([0.05, 0.5, 0.5]), tool.rotation)
    links = [f"{arm}_{name}" for name in HAND_LINKS if name not in FINGER_LINKS]
    found = model.scene_contacts(q, model.scene_geometry(links, [slab]), 1.0)
    return min(contact.distance for contact in found) - depth


@dataclass(frozen=True)
class PalmClearance:
    """The palm's distance behind the tool point [m], what it keeps from the grasped
    object's box [m] and the pads it holds with."""

    pad: FingerPadSpec
    palm_m: float
    keep_m: float
    grip_m: float = PALM_GRIP_M

    @classmethod
    def of(cls, model: RobotModel, arm: str, options: SceneCheckOptions) -> "PalmClearance":
        """The clearance of `model`'s hand for `arm`, keeping the scene check's margin and
        inflation."""
        return cls(model.spec.geometry.finger_pad, palm_distance(model, arm),
                   options.margin + options.inflation)

    def backed_off(self, pose: Pose, held: ObjectGeometry, opening_m: float, step: int,
                   skill: str) -> Pose:
        """`pose` moved back along its approach (its x axis) until the box of the `held`
        object's points keeps `keep_m` from the palm (see the module docstring); the fingers
        open `opening_m` [m].

        Raises:
            PalmOnObject: backed off that far, the pads overlap less than `grip_m` of it.
        """
        approach = pose.rotation[:, 0]
        box = object_box(held, 0.0)
        signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
        corners = box.centre + (signs * box.half_extents) @ box.rotation.T
        reach = float(np.max((pose.position - corners) @ approach))  # toward the palm
        back = reach + self.keep_m - self.palm_m
        if back <= 0.0:
            return pose
        moved = Pose(pose.frame, pose.reference, pose.position - back * approach, pose.rotation)
        between = between_pads(self.pad, moved, opening_m, held.points)
        covered = 0.0
        if len(between):
            pads = (self.pad.start - self.pad.middle, self.pad.end - self.pad.middle)
            covered = (min(pads[1], float(between[:, 0].max()))
                       - max(pads[0], float(between[:, 0].min())))
        if covered < self.grip_m:
            raise PalmOnObject(step, skill, back, covered, self.grip_m)
        return moved
