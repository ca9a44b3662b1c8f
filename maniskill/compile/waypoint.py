"""The instantiated template: Cartesian waypoints of the tool-centre point.

A stage becomes one waypoint (its goal pose and tolerances); `linear` says the
tool moves there on a straight Cartesian line, `free` lets the joint-space
path choose. A gripper action happens on arrival, with the arm at rest.
"""

from dataclasses import dataclass

from maniskill.robot.pose import Pose


@dataclass(frozen=True, eq=False)
class Waypoint:
    """The goal of one stage for one arm's tool-centre point, in base_link."""

    stage: str
    pose: Pose
    position_tolerance_m: float
    orientation_tolerance_deg: float
    motion: str  # "linear" or "free"
    gripper: str = "keep"  # "open", "close" or "keep", on arrival
    gripper_opening_m: float | None = None  # the opening to command with open/close
    dwell_s: float = 0.0  # stay still this long on arrival
    #: How far [deg] the tool may turn about the vertical from `pose` (0: not at all); a
    #: carry's turn about the vertical matters to nothing it is judged by (`ik.py`).
    yaw_tolerance_deg: float = 0.0
    #: Where a linear waypoint's line may end early: anywhere from here on to `pose`, where
    #: the arm's reach ends (None: it goes all the way). A withdraw whose fingers have
    #: cleared what they let go needs no more; the rest of its offset is room it may take.
    least_pose: Pose | None = None


@dataclass(frozen=True, eq=False)
class CartesianPlan:
    """The waypoints of one grounded step for one arm, in order."""

    step: int
    skill: str
    arm: str  # "left" or "right"
    waypoints: tuple[Waypoint, ...]
    grasp_flip: int | None = None  # which of a grasp's two twins it takes (None: no grasp)
    #: The stages in which the fingers may come within the margin of the table (a
    #: fingertip grasp of a flat object, `finger_clearance.py`).
    touch_stages: frozenset[str] = frozenset()
    #: Where the pads will stop on the held object [m]: its span along the closing axis
    #: between them at the grasp (a sloped wall is wider there than at its contacts; None:
    #: no grasp, or nothing between the pads).
    grip_width_m: float | None = None
