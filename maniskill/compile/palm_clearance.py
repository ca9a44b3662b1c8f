"""A grasp backed off along its approach until the palm keeps clear of the grasped object.

The pads reach 20 mm past the tool point along the approach, the palm stops short of it
(37 mm on the R1-Lite: the gripper link's face; the wrist camera sits further back).
A grasp whose contacts lie deeper in the object than that (a mug taken by its handle, whose
body reaches up beside it; a bottle taken from the side at its axis) would put the palm or
the wrist into the object. The scene check, which leaves the grasped object out, would not
see it, so the grasp is backed off straight along the approach, away from the object, until
every point of the object keeps `keep_m` (the scene check's margin and inflation) from the
hand's shapes other than the fingers: the gripper link's box and the wrist camera's
housing, as the model has them, fixed in the tool frame. Measured on the points and on the
hand's own shapes, not on the object's box against the palm's plane: a rim pinch leaning
toward the lip it pours over holds its palm over the cup's open top, clear of the rim, where
the plane would meet the cup's box (docs/compiler.md, "Pouring: what the wrist reaches").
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
from maniskill.exceptions import CompileError
from maniskill.robot.geometry_spec import FingerPadSpec
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from maniskill.robot.scene_geometry import ObstacleBox

Vector = NDArray[np.float64]

#: The backed-off pads still overlap at least this much [m] of the object between them,
#: along the approach (the finger clearance's grip).
PALM_GRIP_M = 0.010
#: The back-off stops within this of the clearance [m], after at most so many steps.
_BACK_OFF_SLACK_M = 1e-5
_BACK_OFF_STEPS = 40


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


@dataclass(frozen=True)
class PalmClearance:
    """The hand's shapes other than the fingers (boxes in the tool frame), what they keep
    from the grasped object's points [m] and the pads it holds with."""

    pad: FingerPadSpec
    hand: tuple[ObstacleBox, ...]
    keep_m: float
    grip_m: float = PALM_GRIP_M

    @classmethod
    def of(cls, model: RobotModel, arm: str, options: SceneCheckOptions) -> "PalmClearance":
        """The clearance of `model`'s hand for `arm`, keeping the scene check's margin and
        inflation."""
        q = model.home
        tool = model.tcp_pose(q, arm).inverse()
        links = [f"{arm}_{name}" for name in HAND_LINKS if name not in FINGER_LINKS]
        hand = tuple(ObstacleBox(box.name, tool.apply(box.centre), box.half_extents,
                                 tool.rotation @ box.rotation)
                     for box in model.link_boxes(q, links))
        return cls(model.spec.geometry.finger_pad, hand, options.margin + options.inflation)

    def distance(self, pose: Pose, points: Vector) -> float:
        """How near [m] the hand at tool pose `pose` comes to `points` (N x 3, base_link);
        0 where one lies inside a shape."""
        local = (np.asarray(points, dtype=float) - pose.position) @ pose.rotation
        nearest = np.inf
        for box in self.hand:
            inside = np.abs((local - box.centre) @ box.rotation) - box.half_extents
            gaps = np.linalg.norm(np.maximum(inside, 0.0), axis=1)
            nearest = min(nearest, float(gaps.min()))
        return nearest

    def backed_off(self, pose: Pose, held: ObjectGeometry, opening_m: float, step: int,
                   skill: str) -> Pose:
        """`pose` moved back along its approach (its x axis) until the `held` object's
        points keep `keep_m` from the hand (see the module docstring); the fingers open
        `opening_m` [m].

        Raises:
            PalmOnObject: backed off that far, the pads overlap less than `grip_m` of it.
        """
        approach = pose.rotation[:, 0]
        back = 0.0
        # Backing off by d moves the hand at most d from any point: step by the shortfall.
        for _ in range(_BACK_OFF_STEPS):
            moved = Pose(pose.frame, pose.reference, pose.position - back * approach,
                         pose.rotation)
            short = self.keep_m - self.distance(moved, held.points)
            if short <= _BACK_OFF_SLACK_M:
                break
            back += short
        if back <= 0.0:
            return pose
        between = between_pads(self.pad, moved, opening_m, held.points)
        covered = 0.0
        if len(between):
            pads = (self.pad.start - self.pad.middle, self.pad.end - self.pad.middle)
            covered = (min(pads[1], float(between[:, 0].max()))
                       - max(pads[0], float(between[:, 0].min())))
        if covered < self.grip_m:
            raise PalmOnObject(step, skill, back, covered, self.grip_m)
        return moved
