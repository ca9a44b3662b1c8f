"""A plan and its joint path made clear of the scene: clearance waypoints first, then free
moves planned around what is in the way.

`ensure_clear` checks the path (`scene_collision.find_scene_collision`). Where a free
waypoint's straight joint-space move sweeps through an obstacle it inserts clearance
waypoints (a lift, a move over the goal, a descent: `with_clearance`) and replans, at most
`max_replans` times. Where that is not enough (the move still collides, or a clearance pose
is out of reach), the colliding free move is planned again between the same two
configurations with RRT-Connect (`free_motion.connect`), checked against the same scene and
the robot itself, at most `reroutes` times. A collision on a straight-line (linear) stage,
or at the start, cannot be moved around: it is a `CollisionRisk`.
"""

import itertools
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.clearance_waypoints import with_clearance
from maniskill.compile.free_motion import FreeMotionOptions, connect
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.hand_links import hand_points
from maniskill.compile.joint_path import JointPath, JointSegment, joint_line, tool_positions
from maniskill.compile.scene_check_records import (
    IntendedContacts,
    SceneCheckOptions,
    SceneCollision,
)
from maniskill.compile.scene_collision import configuration_check, find_scene_collision
from maniskill.compile.scene_collision_risk import risk_of
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.compile.waypoint import CartesianPlan
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

#: Rerouted paths are densified to this joint spacing [rad] (as free moves are).
REROUTE_JOINT_STEP = 0.1
#: The extra margin [m] the planner keeps from the scene, beyond the check's own.
REROUTE_EXTRA_MARGIN = 0.01


def ensure_clear(
    model: RobotModel,
    plan: CartesianPlan,
    path: JointPath,
    step: GroundedStep,
    replan: Callable[[CartesianPlan], JointPath],
    options: SceneCheckOptions | None = None,
    intended: IntendedContacts | None = None,
) -> tuple[CartesianPlan, JointPath]:
    """The plan and joint path, made clear of the scene (see the module docstring);
    `replan` gives the joint path of a plan with clearance waypoints.

    Raises:
        CollisionRisk: a collision on a linear stage, at the start, or still after the
            clearance replans and reroutes (with the number of replans tried).
        IKFailed, JointPathError: from `replan`, when no reroute is allowed.
    """
    opts = options or SceneCheckOptions()
    start_tool = model.tcp_pose(path.start, plan.arm)
    replans = reroutes = 0
    clearance_reachable = True
    while True:
        found = find_scene_collision(model, path, step, plan, opts, intended).collision
        if found is None:
            return plan, path
        index = found.waypoint
        if index is None or plan.waypoints[index].motion != "free":
            raise risk_of(step, found, opts, replans, model, path)
        if replans < opts.max_replans and clearance_reachable:
            clearance = with_clearance(
                plan, step, index, start_tool, opts, hand_points(model, plan.arm)
            )
            try:
                path, plan = replan(clearance), clearance
                replans += 1
                continue
            except IKFailed:
                if opts.reroutes == 0:
                    raise
                clearance_reachable = False  # go around instead
        if reroutes == opts.reroutes:
            raise risk_of(step, found, opts, replans, model, path)
        # Going around helps only if nothing else collides: the straight stages first.
        free = frozenset(w.stage for w in plan.waypoints if w.motion == "free")
        fixed = find_scene_collision(model, path, step, plan, opts, intended, free).collision
        if fixed is not None:
            raise risk_of(step, fixed, opts, replans, model, path)
        rerouted = reroute(model, path, step, plan, found, opts, intended)
        if rerouted is None:
            raise risk_of(step, found, opts, replans, model, path)
        path = rerouted
        reroutes += 1


def reroute(
    model: RobotModel,
    path: JointPath,
    step: GroundedStep,
    plan: CartesianPlan,
    found: SceneCollision,
    options: SceneCheckOptions | None = None,
    intended: IntendedContacts | None = None,
) -> JointPath | None:
    """`path` with the free move of stage `found.stage` planned around the scene between
    the same two configurations; None when the planner finds no way within its time."""
    opts = options or SceneCheckOptions()
    located = _free_move(path, found.stage)
    if located is None:
        return None
    segment, first, last = located
    points = path.segments[segment].waypoints
    limits = [model.operating_position_limits(j) for j in path.joint_names]
    lower = np.array([low for low, _ in limits])
    upper = np.array([high for _, high in limits])
    # The planner checks its motions at a finite resolution: it keeps a wider margin, so
    # that the path, checked densely again afterwards, clears the real one in between.
    wider = replace(opts, margin=opts.margin + REROUTE_EXTRA_MARGIN)
    valid = configuration_check(model, path, step, plan, segment, found.stage, wider, intended)
    vertices = connect(
        points[first - 1],
        points[last],
        lower,
        upper,
        valid,
        FreeMotionOptions(max_checks=opts.reroute_checks, seed=step.index + 1),
    )
    if vertices is None:
        return None
    dense = _densify(vertices)
    return _spliced(model, path, segment, first, last, dense, found.stage)


def _free_move(path: JointPath, stage: str) -> tuple[int, int, int] | None:
    """The segment and the point range [first, last] (first >= 1) of `stage`'s move."""
    for number, segment in enumerate(path.segments):
        hits = [k for k in range(1, len(segment.stages)) if segment.stages[k] == stage]
        if hits:
            first = hits[0]
            last = first
            while last + 1 < len(segment.stages) and segment.stages[last + 1] == stage:
                last += 1
            return number, first, last
    return None


def _densify(vertices: list[Vector]) -> Vector:
    """The polyline through `vertices` with points at most REROUTE_JOINT_STEP apart (the
    first vertex left out: it is the point before the move)."""
    return np.concatenate(
        [joint_line(a, b, REROUTE_JOINT_STEP) for a, b in itertools.pairwise(vertices)]
    )


def _spliced(
    model: RobotModel,
    path: JointPath,
    segment: int,
    first: int,
    last: int,
    points: Vector,
    stage: str,
) -> JointPath:
    old = path.segments[segment]
    tools = tool_positions(model, path.start, path.joint_names, points, path.arm)
    waypoints = np.concatenate([old.waypoints[:first], points, old.waypoints[last + 1 :]])
    positions = np.concatenate([old.tool_positions[:first], tools, old.tool_positions[last + 1 :]])
    stages = (*old.stages[:first], *(stage,) * len(points), *old.stages[last + 1 :])
    new = JointSegment(waypoints, stages, positions, old.end)
    return replace(path, segments=(*path.segments[:segment], new, *path.segments[segment + 1 :]))
