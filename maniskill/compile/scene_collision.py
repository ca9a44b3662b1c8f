"""Collision with the scene: the arm, its gripper and the held object along a joint path,
against the table and the other objects (`scene_obstacles`).

The moving arm's links (`{arm}_*`: arm links, gripper, fingers, wrist camera) are checked, and the
held object as a box fixed in the tool frame while the gripper has it. The path is checked
as executed: along the curve the timing moves each segment along (the spline through its
waypoints, `executed_path.executed_samples`), not the straight pieces between them, at
samples at most `max_tool_step` [m] of tool travel and `max_joint_step` [rad] of joint
travel apart.

Intended contacts are allowed and named in the report (`scene_check_records`); clearance
waypoints where a free move sweeps through an obstacle are `clearance_waypoints`.

Free moves (straight joint-space lines between IK solutions) are also checked against the
robot itself at every sample (`RobotModel.self_collisions`: the other arm, the torso): such
a hit is reported like a scene collision, its "obstacle" the other link.

The fingers follow the gripper: an `open` sets them to its opening; a `close` closes them
to its opening when the step holds nothing (Press) and otherwise leaves them where they are
(they stop on the object, which they may touch).
"""

from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.executed_path import executed_samples
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.hand_links import FINGER_LINKS, GRIPPER_LINKS, WRIST_LINK
from maniskill.compile.joint_path import JointPath, SegmentEnd
from maniskill.compile.scene_check_records import (
    AllowedContact,
    IntendedContacts,
    SceneCheckOptions,
    SceneCollision,
    SceneReport,
    held_at_start,
)
from maniskill.compile.scene_collision_risk import risk_of
from maniskill.compile.scene_obstacles import TABLE, contents_of, object_box, scene_obstacles
from maniskill.compile.waypoint import CartesianPlan
from maniskill.robot.robot_model import RobotModel
from maniskill.robot.scene_geometry import CarriedBox, SceneGeometry

Vector = NDArray[np.float64]


class _PathCheck:
    """One path's check: the two scene geometries (held object free or carried) and the
    per-sample classification of contacts."""

    def __init__(
        self,
        model: RobotModel,
        path: JointPath,
        step: GroundedStep,
        options: SceneCheckOptions,
        intended: IntendedContacts,
        actions: list[str],
    ) -> None:
        self.model, self.path, self.step = model, path, step
        self.opts, self.intended = options, intended
        self.arm = path.arm
        self.tcp = model.spec.gripper(path.arm).tcp.name
        self.links = tuple(n for n in model.spec.facts.links if n.startswith(f"{path.arm}_"))
        other = next(side for side in model.spec.grippers if side != path.arm)
        self.others = tuple(n for n in model.spec.facts.links if n.startswith(f"{other}_"))
        self.gripper = {f"{path.arm}_{name}" for name in GRIPPER_LINKS}
        self.fingers = {f"{path.arm}_{name}" for name in FINGER_LINKS}
        self.wrist = f"{path.arm}_{WRIST_LINK}"
        self.obstacles = scene_obstacles(step, options)
        # What stands in the held object moves with it once it is carried (a cup's bricks).
        self.contents = (() if step.held is None else
                         contents_of(step.held, tuple(step.obstacles)))
        self.grasping = step.held is not None and ("close" in actions or "open" in actions)
        self._free: SceneGeometry | None = None
        self._carried: SceneGeometry | None = None
        self.resting: set[str] = set()
        self.allowed: dict[tuple[str, str], AllowedContact] = {}

    def free_scene(self) -> SceneGeometry:
        if self._free is None:
            boxes = list(self.obstacles)
            if self.step.held is not None:
                held = self.step.held
                boxes.append(object_box(held, self.opts.inflation))
            self._free = self.model.scene_geometry(self.links, boxes)
        return self._free

    def carry(self, q: Vector) -> None:
        """The held object is taken at `q`: its points in the tool frame from then on."""
        held = self.step.held
        if held is None:
            return
        if self.intended.held_pinned:
            # Pinned by the other arm: only a bending flap moves (`scene_check_records`).
            self._carried = self.model.scene_geometry(self.links, self.obstacles)
            return
        tool = self.model.frame_pose(q, self.tcp)
        inside = {o.name for o in self.contents}
        points = np.concatenate([held.points, *(o.points for o in self.contents)])
        box = CarriedBox.upright_in(held.name, self.tcp, tool, points, self.opts.inflation)
        obstacles = tuple(o for o in self.obstacles if o.name not in inside)
        # What this arm carries may not touch the other arm either (the robot's own pairs
        # cover the arms, not the held object).
        self._carried = self.model.scene_geometry(self.links, obstacles, (box,), self.others)
        self.resting = {
            c.obstacle
            for c in self.model.scene_contacts(q, self._carried, self.opts.margin)
            if c.link == held.name
        }

    def drop(self) -> None:
        self._carried = None
        self.resting = set()

    def check(self, q: Vector, sample: int, stage: str) -> tuple[str, str, float] | None:
        """The first contact at `q` that is not intended, else None (intended ones noted)."""
        scene = self._carried or self.free_scene()
        held = self.step.held.name if self.step.held is not None else None
        target = self.step.target.name if self.step.target is not None else None
        carried = self._carried is not None
        touching = set()
        for contact in self.model.scene_contacts(q, scene, self.opts.margin):
            link, obstacle = contact.link, contact.obstacle
            reason = None
            if link in self.fingers and obstacle == TABLE and stage in self.intended.touch_stages:
                # A fingertip grasp: within the margin is intended, into the table is not
                # (the backend's force limit is for what the arm does past its plan).
                if contact.distance >= 0.0:
                    reason = "touch"
            elif carried and link == held:
                touching.add(obstacle)
                if obstacle in self.resting:
                    reason = "resting"
                elif obstacle == target and stage in self.intended.place_stages:
                    reason = "place"
            elif link == self.wrist and obstacle == held and self.grasping and not carried:
                # The wrist behind the palm comes within the margin of the object it grasps
                # from the side; within the margin is intended, overlapping it is not.
                if contact.distance >= 0.0:
                    reason = "grasp"
            elif link in self.gripper and obstacle != TABLE:
                if not carried and obstacle == held and self.grasping:
                    reason = "grasp"
                elif obstacle == target and stage in self.intended.press_stages:
                    reason = "press"
            if reason is None:
                return link, obstacle, contact.distance
            self.allowed.setdefault(
                (link, obstacle), AllowedContact(link, obstacle, reason, sample, contact.distance)
            )
        if carried:
            self.resting &= touching  # a resting contact ends once the two separate
        return None


def find_scene_collision(
    model: RobotModel,
    path: JointPath,
    step: GroundedStep,
    plan: CartesianPlan | None = None,
    options: SceneCheckOptions | None = None,
    intended: IntendedContacts | None = None,
    skip: frozenset[str] = frozenset(),
) -> SceneReport:
    """Checks `path` (the joint path of `plan`, if given: its gripper actions say when the
    held object is taken) against the scene of `step`, except the moves of the stages in
    `skip`; returns the report, whose `collision` is the first real collision or None.

    Raises:
        UnknownFrameError: the model lacks a link of the arm (a broken robot file).
    """
    opts = options or SceneCheckOptions()
    checker, q = _start(model, path, step, plan, opts, intended)
    indices = [model.index(j) for j in path.joint_names]
    waypoint_of = _waypoint_index(plan)
    # Free moves are straight joint-space lines that no IK solve checked on the way: they
    # are checked against the robot itself too (the other arm included).
    free = {w.stage for w in plan.waypoints if w.motion == "free"} if plan is not None else set()
    sample = 0
    hit = checker.check(q, sample, "start")
    if hit is not None:
        first = q[indices].copy()
        return _report(
            checker, sample + 1, SceneCollision(*hit[:2], 0, "start", hit[2], None, first)
        )
    for number, segment in enumerate(path.segments):
        samples, toward = executed_samples(segment, opts.max_tool_step, opts.max_joint_step)
        for arm, k in zip(samples, toward, strict=True):
            sample += 1
            q[indices] = arm
            stage = segment.stages[k]
            if stage in skip:
                continue
            hit = checker.check(q, sample, stage)
            if hit is None and stage in free:
                touching = model.self_collisions(q, path.arm)
                if touching:
                    hit = (*touching[0], 0.0)
            if hit is not None:
                found = SceneCollision(
                    hit[0],
                    hit[1],
                    sample,
                    stage,
                    hit[2],
                    waypoint_of.get(stage),
                    q[indices].copy(),
                    number,
                )
                return _report(checker, sample + 1, found)
        q[indices] = segment.waypoints[-1]
        _arrive(model, q, path, step, checker, segment.end)
    return _report(checker, sample + 1, None)


def _start(
    model: RobotModel,
    path: JointPath,
    step: GroundedStep,
    plan: CartesianPlan | None,
    opts: SceneCheckOptions,
    intended: IntendedContacts | None,
) -> tuple["_PathCheck", Vector]:
    """The checker of `path` and the configuration it starts in (the held object taken if
    the step starts with it in hand)."""
    actions = [s.end.action for s in path.segments if s.end is not None]
    if plan is not None:
        actions = [w.gripper for w in plan.waypoints]
    intended = intended or IntendedContacts()
    if plan is not None and plan.touch_stages:
        intended = replace(intended, touch_stages=intended.touch_stages | plan.touch_stages)
    checker = _PathCheck(model, path, step, opts, intended, actions)
    q = model.configuration(path.start).copy()
    if held_at_start(step, path.arm, actions):
        checker.carry(q)
    return checker, q


def _arrive(
    model: RobotModel,
    q: Vector,
    path: JointPath,
    step: GroundedStep,
    checker: "_PathCheck",
    end: SegmentEnd | None,
) -> None:
    """What a segment's end does: the fingers move, the held object is taken or let go."""
    if end is None:
        return
    _move_fingers(model, q, path.arm, end, step.held is not None)
    if step.held is not None and end.action == "close":
        checker.carry(q)
    elif step.held is not None and end.action == "open":
        checker.drop()


def _move_fingers(
    model: RobotModel, q: Vector, arm: str, end: SegmentEnd, holds_something: bool
) -> None:
    """Sets the arm's finger joints in `q` for the gripper action at `end` (in place)."""
    if end.opening_m is None or (end.action == "close" and holds_something):
        return
    gripper = model.spec.gripper(arm)
    for joint, value in zip(gripper.fingers, gripper.finger_positions(end.opening_m), strict=True):
        q[model.index(joint)] = value


def _report(checker: _PathCheck, samples: int, collision: SceneCollision | None) -> SceneReport:
    allowed = tuple(sorted(checker.allowed.values(), key=lambda a: (a.sample, a.link)))
    return SceneReport(samples, allowed, checker.obstacles, collision)


def _waypoint_index(plan: CartesianPlan | None) -> dict[str, int]:
    """Each stage name's first plan waypoint index (free waypoints preferred)."""
    if plan is None:
        return {}
    index: dict[str, int] = {}
    for i, waypoint in enumerate(plan.waypoints):
        if waypoint.stage not in index or (
            waypoint.motion == "free" and plan.waypoints[index[waypoint.stage]].motion != "free"
        ):
            index[waypoint.stage] = i
    return index


def check_scene_collisions(
    model: RobotModel,
    path: JointPath,
    step: GroundedStep,
    plan: CartesianPlan | None = None,
    options: SceneCheckOptions | None = None,
    intended: IntendedContacts | None = None,
) -> SceneReport:
    """As `find_scene_collision`, but a real collision raises.

    Raises:
        CollisionRisk: the first link (or the held object) closer than the margin to an
            obstacle it may not touch, with the sample, stage and distance.
    """
    opts = options or SceneCheckOptions()
    report = find_scene_collision(model, path, step, plan, opts, intended)
    if report.collision is not None:
        raise risk_of(step, report.collision, opts, 0, model, path)
    return report

def configuration_check(
    model: RobotModel,
    path: JointPath,
    step: GroundedStep,
    plan: CartesianPlan | None,
    segment: int,
    stage: str,
    options: SceneCheckOptions | None = None,
    intended: IntendedContacts | None = None,
) -> Callable[[Vector], bool]:
    """A check of single configurations of `path`'s arm in stage `stage` of segment
    `segment`: given the arm's joints [rad], whether they touch nothing they may not (the
    scene as the segment sees it: the held object carried or free, the fingers as the
    gripper left them) and the robot does not collide with itself."""
    opts = options or SceneCheckOptions()
    checker, q = _start(model, path, step, plan, opts, intended)
    indices = [model.index(j) for j in path.joint_names]
    for before in path.segments[:segment]:
        q[indices] = before.waypoints[-1]
        _arrive(model, q, path, step, checker, before.end)

    def valid(arm: Vector) -> bool:
        q[indices] = arm
        return checker.check(q, 0, stage) is None and not model.self_collisions(q, path.arm)

    return valid
