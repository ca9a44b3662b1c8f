"""Clearance waypoints: where a free move sweeps through an obstacle, a straight lift over
the obstacles, a free move over the goal at that height and a straight descent to it.
"""

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.hand_links import HAND_LINK_RADIUS
from maniskill.compile.scene_check_records import SceneCheckOptions, held_at_start
from maniskill.compile.scene_obstacles import TABLE, scene_obstacles
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]


def with_clearance(
    plan: CartesianPlan,
    step: GroundedStep,
    waypoint: int,
    start_tool: Pose,
    options: SceneCheckOptions | None = None,
    hand_points: Vector | None = None,
) -> CartesianPlan:
    """`plan` with clearance waypoints before its free waypoint `waypoint`: a straight lift
    from the previous pose (`start_tool`, the tool-centre pose where the plan starts, for the
    first) to the obstacles' top plus the clearance plus how far the held object, or the
    hand (`hand_points`, its links' origins in the tool frame [m], see `hand_points`),
    hangs below the tool, a free move over the goal at that height, and a straight
    descent to the goal.

    Raises:
        ValueError: `waypoint` is not the index of a free waypoint of `plan`.
    """
    opts = options or SceneCheckOptions()
    if not (0 <= waypoint < len(plan.waypoints)) or plan.waypoints[waypoint].motion != "free":
        raise ValueError(f"waypoint {waypoint} of step {plan.step} is not a free waypoint")
    goal = plan.waypoints[waypoint]
    before = plan.waypoints[waypoint - 1].pose if waypoint > 0 else start_tool
    tops = [box.top for box in scene_obstacles(step, opts) if box.name != TABLE]
    hand = 0.0
    if hand_points is not None and len(hand_points):
        hand = max(
            float(np.max(-(np.asarray(hand_points) @ rotation.T)[:, 2])) + HAND_LINK_RADIUS
            for rotation in (before.rotation, goal.pose.rotation)
        )
    height = (
        max([step.table_height, *tops])
        + opts.clearance
        + max(_hang(plan, step, waypoint, start_tool), hand, 0.0)
    )
    inserted: list[Waypoint] = []
    if before.position[2] < height:
        lifted = Pose(
            before.frame,
            before.reference,
            np.array([before.position[0], before.position[1], height]),
            before.rotation,
        )
        inserted.append(
            replace(
                goal,
                stage=f"{goal.stage}_clearance_lift",
                pose=lifted,
                motion="linear",
                gripper="keep",
                gripper_opening_m=None,
                dwell_s=0.0,
            )
        )
    over = Pose(
        goal.pose.frame,
        goal.pose.reference,
        np.array([*goal.pose.position[:2], max(height, goal.pose.position[2])]),
        goal.pose.rotation,
    )
    inserted.append(
        replace(
            goal,
            stage=f"{goal.stage}_clearance_over",
            pose=over,
            motion="free",
            gripper="keep",
            gripper_opening_m=None,
            dwell_s=0.0,
        )
    )
    descent = replace(goal, motion="linear")
    waypoints = (*plan.waypoints[:waypoint], *inserted, descent, *plan.waypoints[waypoint + 1 :])
    return replace(plan, waypoints=waypoints)


def _hang(plan: CartesianPlan, step: GroundedStep, waypoint: int, start_tool: Pose) -> float:
    """How far [m] the held object reaches below the tool-centre point on the way to
    `waypoint` (0 when the gripper does not have it then)."""
    if step.held is None:
        return 0.0
    earlier = [w for w in plan.waypoints[:waypoint] if w.gripper != "keep"]
    actions = [w.gripper for w in plan.waypoints]
    if earlier and earlier[-1].gripper == "close":
        reference = earlier[-1].pose
    elif not earlier and held_at_start(step, plan.arm, actions):
        reference = start_tool
    else:
        return 0.0
    return max(0.0, float(reference.position[2] - step.held.points[:, 2].min()))
