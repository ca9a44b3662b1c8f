"""Collision with the scene: the arm, its gripper and the held object along a joint path,
against the table and the other objects, with clearance waypoints where a free move sweeps
through an obstacle.

Obstacles are upright boxes in base_link: one per object of the step (its points' box,
turned about z to their footprint's minimum-area rectangle, a disc's the upright cylinder
around it, grown by `inflation`), the table a slab whose top is the step's `table_height`.
The moving arm's links (`{arm}_*`: arm links, gripper, fingers, wrist camera) are checked, and the
held object as a box fixed in the tool frame while the gripper has it. The path is checked
as executed: along the curve the timing moves each segment along (the spline through its
waypoints, `executed_path.executed_samples`), not the straight pieces between them, at
samples at most `max_tool_step` [m] of tool travel and `max_joint_step` [rad] of joint
travel apart.

Intended contacts are allowed and named in the report:

- `grasp`: the gripper and fingers with the step's held object, in a plan that opens or
  closes the gripper, while the object stands free (before the close, after an open);
- `place`: the held object with its target from the place stages on (`IntendedContacts`;
  from the DSL: the last `move_above_target` stage and after);
- `press`: the gripper and fingers with the target in the press stages (every stage of a
  skill that has a `press_along` stage);
- `resting`: what the held object touches when the gripper takes it (or when the step
  starts with it in hand), until the two have separated by the margin.

The table is allowed to touch nothing.

Free moves (straight joint-space lines between IK solutions) are also checked against the
robot itself at every sample (`RobotModel.self_collisions`: the other arm, the torso): such
a hit is reported like a scene collision, its "obstacle" the other link.

The fingers follow the gripper: an `open` sets them to its opening; a `close` closes them
to its opening when the step holds nothing (Press) and otherwise leaves them where they are
(they stop on the object, which they may touch).
"""

import weakref
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.executed_path import executed_samples
from maniskill.compile.grounded_step import GroundedStep, ObjectGeometry
from maniskill.compile.joint_path import JointPath, SegmentEnd
from maniskill.compile.timing import time_joint_path
from maniskill.compile.trajectory_errors import TimingFailed
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.library import SkillLibrary
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from maniskill.robot.scene_geometry import CarriedBox, ObstacleBox, SceneGeometry

Vector = NDArray[np.float64]

TABLE = "table"
FINGER_LINKS = ("gripper_finger_link1", "gripper_finger_link2")
GRIPPER_LINKS = ("gripper_link", *FINGER_LINKS)
#: The arm link the gripper is mounted on.
WRIST_LINK = "arm_link6"
#: The links of the hand whose reach below the tool-centre point the clearance height adds
#: (the wrist camera sticks out 7.5 cm along the tool's z: below it when the tool is level).
CAMERA_LINK = "D405_link"
HAND_LINKS = (*GRIPPER_LINKS, CAMERA_LINK)
#: How far a hand link's shapes reach around its frame's origin [m] (a bound, not a fit).
HAND_LINK_RADIUS = 0.03


@dataclass(frozen=True)
class SceneCheckOptions:
    """The safety `margin` [m], the objects' box `inflation` [m], the table slab's
    `table_thickness` [m] and its x range and y half width [m] in base_link, the sample
    spacing (`max_tool_step` [m], `max_joint_step` [rad]), the `clearance` [m] above the
    obstacles of an inserted waypoint, at most `max_replans` clearance insertions, and at
    most `reroutes` free moves planned around obstacles (`clear_path`), each within
    `reroute_checks` state checks (a count, not a time: the same answer on any machine)."""

    margin: float = 0.005
    inflation: float = 0.005
    table_thickness: float = 0.05
    table_x: tuple[float, float] = (0.20, 0.85)
    table_half_width: float = 0.60
    max_tool_step: float = 0.01
    max_joint_step: float = 0.05
    clearance: float = 0.05
    max_replans: int = 2
    reroutes: int = 2
    reroute_checks: int = 4000


@dataclass(frozen=True)
class IntendedContacts:
    """The stages in which the held object may touch the target (`place_stages`), the
    gripper may touch the target (`press_stages`), and the fingers may come within the
    margin of the table without touching it (`touch_stages`: a fingertip grasp)."""

    place_stages: frozenset[str] = frozenset()
    press_stages: frozenset[str] = frozenset()
    touch_stages: frozenset[str] = frozenset()


@dataclass(frozen=True)
class AllowedContact:
    """An intended contact found along the path: who touched what, why it is allowed
    (`grasp`, `place`, `press`, `resting`, `touch`), at which sample first and how close [m]."""

    link: str
    obstacle: str
    reason: str
    sample: int
    distance: float


@dataclass(frozen=True)
class SceneCollision:
    """The first real collision along a path: link, obstacle, sample, stage, distance [m],
    the index of the plan waypoint being moved to (None: not known), the arm's joints there
    and the path segment (None: not known)."""

    link: str
    obstacle: str
    sample: int
    stage: str
    distance: float
    waypoint: int | None
    configuration: Vector | None = None  # the arm's joints there [rad]
    segment: int | None = None  # the index of the path segment it lies on


@dataclass(frozen=True)
class SceneReport:
    """What the check did: the samples checked, the intended contacts met, the obstacles
    (boxes, table included) and the first real collision (None: the path is clear)."""

    samples: int
    allowed: tuple[AllowedContact, ...]
    obstacles: tuple[ObstacleBox, ...]
    collision: SceneCollision | None


def intended_contacts(library: SkillLibrary, step: GroundedStep) -> IntendedContacts:
    """The intended-contact stages of `step`'s skill, from its DSL primitives: place from the
    last `move_above_target` stage on, press in every stage of a skill with a `press_along`
    stage (its approach stops close above the target).

    Raises:
        UnknownSkill: the library has no such atomic skill.
    """
    stages = library.atomic_skill(step.skill).stages_for(step.mode)
    names = [s.name for s in stages]
    above = [i for i, s in enumerate(stages) if s.primitive == "move_above_target"]
    place = frozenset(names[above[-1] :]) if above else frozenset()
    pressing = any(s.primitive == "press_along" for s in stages)
    press = set(names) if pressing else set()
    return IntendedContacts(place, frozenset(press))


def scene_obstacles(
    step: GroundedStep, options: SceneCheckOptions | None = None
) -> tuple[ObstacleBox, ...]:
    """The table slab and one box per object of `step` other than its held object (the
    obstacles, then the target), in base_link."""
    opts = options or SceneCheckOptions()
    low, high = opts.table_x
    table = ObstacleBox(
        TABLE,
        np.array([(low + high) / 2.0, 0.0, step.table_height - opts.table_thickness / 2.0]),
        np.array([(high - low) / 2.0, opts.table_half_width, opts.table_thickness / 2.0]),
    )
    objects = [*step.obstacles]
    if step.target is not None and (step.held is None or step.target.name != step.held.name):
        objects.append(step.target)
    boxes = [object_box(o, opts.inflation) for o in objects]
    return (table, *boxes)


#: The boxes already fitted to each grounded object, by inflation: a footprint's hull costs
#: about 2 ms on a 3000-point cloud and every arm, twin and replan checks the same objects.
_BOXES: "weakref.WeakKeyDictionary[ObjectGeometry, dict[float, ObstacleBox]]" = (
    weakref.WeakKeyDictionary())


def object_box(geometry: ObjectGeometry, inflation: float) -> ObstacleBox:
    """The upright box (a disc's cylinder) of a grounded object's points, grown by
    `inflation` [m] (`ObstacleBox.upright_around`), fitted once per object."""
    fitted = _BOXES.setdefault(geometry, {})
    if inflation not in fitted:
        fitted[inflation] = ObstacleBox.upright_around(geometry.name, geometry.points,
                                                       inflation)
    return fitted[inflation]


def _held_at_start(step: GroundedStep, plan_arm: str, actions: list[str]) -> bool:
    if step.held is None:
        return False
    if any(h.arm == plan_arm and h.object == step.held.name for h in step.holding):
        return True
    return "close" not in actions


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
        tool = self.model.frame_pose(q, self.tcp)
        box = CarriedBox.around(
            held.name, self.tcp, tool.inverse().apply(held.points), self.opts.inflation
        )
        # What this arm carries may not touch the other arm either (the robot's own pairs
        # cover the arms, not the held object).
        self._carried = self.model.scene_geometry(self.links, self.obstacles, (box,), self.others)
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
    if _held_at_start(step, path.arm, actions):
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


def risk_of(
    step: GroundedStep,
    found: SceneCollision,
    opts: SceneCheckOptions,
    replans: int,
    model: RobotModel | None = None,
    path: JointPath | None = None,
) -> CollisionRisk:
    """The `CollisionRisk` of a collision found in `step` on `path`, after `replans`
    replans; given the model and the path, its time is worked out when asked for."""
    when = None
    if model is not None and path is not None and found.configuration is not None:
        configuration, segment = found.configuration, found.segment

        def when() -> float | None:
            return time_of(model, path, configuration, segment)

    return CollisionRisk(
        step.index,
        found.link,
        found.obstacle,
        found.sample,
        found.stage,
        found.distance,
        opts.margin,
        replans,
        when,
    )


def time_of(
    model: RobotModel, path: JointPath, configuration: Vector, segment: int | None = None
) -> float | None:
    """When the timed trajectory of `path` (default timing) comes nearest to the arm joints
    `configuration` [s], within segment `segment` if given (a path that comes back the way it
    went meets the same joints twice); None if the path cannot be timed."""
    through = path if segment is None else replace(path, segments=path.segments[: segment + 1])
    try:
        trajectory = time_joint_path(model, through)
        first = 0
        if segment:
            before = replace(path, segments=path.segments[:segment])
            first = time_joint_path(model, before).sample_count - 1
    except TimingFailed:
        return None
    gaps = np.max(np.abs(trajectory.positions[first:] - configuration), axis=1)
    return float(trajectory.times[first + int(np.argmin(gaps))])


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
    elif not earlier and _held_at_start(step, plan.arm, actions):
        reference = start_tool
    else:
        return 0.0
    return max(0.0, float(reference.position[2] - step.held.points[:, 2].min()))


def hand_points(model: RobotModel, arm: str) -> Vector:
    """The origins of the hand's links (`HAND_LINKS`) in the arm's tool frame [m] (K x 3)."""
    q = model.configuration()
    tool = model.tcp_pose(q, arm).inverse()
    return np.array(
        [tool.apply(model.frame_pose(q, f"{arm}_{link}").position) for link in HAND_LINKS]
    )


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
