"""Cartesian plan → joint path: the arm's joint waypoints, split into segments at gripper
events (the path half of the toppra split; `timing` is the algorithm).

A `linear` waypoint is reached along a straight tool line (one with a `least_pose` may end
anywhere past it, where the arm's reach ends): the tool-centre point's position
is interpolated linearly and its rotation by slerp, at most `max_cartesian_step` [m] of tool
travel (and `max_rotation_step` [rad] of tool rotation) apart, each pose solved by IK from
the previous solution, without restarts, and refused if a joint jumps more than
`max_joint_jump` [rad] between neighbours (a branch change would leave the line). A `free`
waypoint is solved once (restarts allowed) and the joints move there along a straight line
in joint space, densified to at most `max_joint_step` [rad] per joint so that the timing
spline stays close to it. Where the linear waypoints after a free one cannot be followed
from the branch its solution is in, the free waypoint is entered in another, found by
tracing the lines back from their far end (`tool_line.traced_back`). A waypoint whose
gripper action is `open` or `close`, or that asks for a dwell, ends the segment: the arm
comes to rest there, and the next segment starts from rest at the same configuration.
"""

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.tool_line import follow_line, tool_line, traced_back, waypoint_tolerance
from maniskill.compile.trajectory_errors import IKFailed, JointPathError
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.read_only_array import read_only_array
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

MOTIONS = ("linear", "free")
GRIPPER_ACTIONS = ("open", "close", "keep")


@dataclass(frozen=True)
class JointPathOptions:
    """Path settings: Cartesian spacing of linear stages [m] and [rad], joint spacing of free
    stages [rad], the largest joint jump allowed between linear samples [rad], the shortest
    dwell at a gripper open or close [s], and the IK options."""

    max_cartesian_step: float = 0.01
    max_rotation_step: float = 0.05
    max_joint_step: float = 0.1
    max_joint_jump: float = 0.25
    min_gripper_dwell: float = 0.2
    ik: IKOptions = field(default_factory=IKOptions)


@dataclass(frozen=True, eq=False)
class SegmentEnd:
    """What happens when a segment arrives: the gripper `action` ("open", "close" or
    "keep"), the opening to command [m] (None for "keep"), the dwell [s] and the stage."""

    action: str
    opening_m: float | None
    dwell_s: float
    stage: str


@dataclass(frozen=True, eq=False)
class JointSegment:
    """The joint waypoints (K x 6) [rad] of one rest-to-rest motion of the arm, the stage
    each waypoint belongs to, the tool-centre point's positions (K x 3) [m] there, and what
    happens on arrival (None: the plan's last segment, nothing but arrival)."""

    waypoints: Vector
    stages: tuple[str, ...]
    tool_positions: Vector
    end: SegmentEnd | None

    def __post_init__(self) -> None:
        object.__setattr__(self, "waypoints", read_only_array(self.waypoints))
        object.__setattr__(self, "tool_positions", read_only_array(self.tool_positions))

    @property
    def moves(self) -> bool:
        """Whether the segment moves at all (more than one distinct waypoint)."""
        return bool(
            len(self.waypoints) > 1 and np.max(np.abs(np.diff(self.waypoints, axis=0))) > 0.0
        )


@dataclass(frozen=True, eq=False)
class JointPath:
    """The joint path of one Cartesian plan: step and skill, the arm and its joints, the
    full start configuration [rad or m] (the other joints stay there) and the segments."""

    step: int
    skill: str
    arm: str
    joint_names: tuple[str, ...]
    start: Vector
    segments: tuple[JointSegment, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "start", read_only_array(self.start))

    @property
    def end(self) -> Vector:
        """The arm's last joint waypoint [rad]."""
        last: Vector = self.segments[-1].waypoints[-1]
        return last


def plan_joint_path(
    model: RobotModel, plan: CartesianPlan, start: Vector, options: JointPathOptions | None = None,
    lookahead: tuple[Waypoint, ...] = (),
) -> JointPath:
    """The joint path of `plan` for its arm, starting at the full configuration `start`.
    `lookahead`: linear waypoints the next step will follow from where this plan ends; the
    plan's last free waypoint is entered in a branch from which they can be followed too
    (their configurations are not part of the path).

    Raises:
        JointPathError: the plan has no waypoints, an unknown arm, motion or gripper action,
            a tolerance that is not positive, or a pose not in base_link.
        IKFailed: a waypoint (or a pose on a linear stage) cannot be reached.
    """
    opts = options or JointPathOptions()
    _check_plan(model, plan)
    solver = ArmIK(model, plan.arm, opts.ik)
    first = model.configuration(start)
    samples = _waypoint_samples(model, solver, plan.waypoints, first, opts, lookahead)
    frame = solver.frame
    points: list[Vector] = [first[solver.indices].copy()]
    stages: list[str] = ["start"]
    tools: list[Vector] = [model.frame_pose(first, frame).position.copy()]
    segments: list[JointSegment] = []
    for waypoint, configurations in zip(plan.waypoints, samples, strict=True):
        for q in configurations:
            points.append(q[solver.indices].copy())
            stages.append(waypoint.stage)
            tools.append(model.frame_pose(q, frame).position.copy())
        end = _segment_end(waypoint, opts)
        if end is not None:
            segments.append(JointSegment(np.array(points), tuple(stages), np.array(tools), end))
            points, stages, tools = [points[-1]], [waypoint.stage], [tools[-1]]
    if len(points) > 1 or not segments:
        segments.append(JointSegment(np.array(points), tuple(stages), np.array(tools), None))
    return JointPath(
        plan.step, plan.skill, plan.arm, solver.joint_names, start=first, segments=tuple(segments)
    )


def _waypoint_samples(
    model: RobotModel,
    solver: ArmIK,
    waypoints: tuple[Waypoint, ...],
    q: Vector,
    opts: JointPathOptions,
    lookahead: tuple[Waypoint, ...] = (),
) -> list[list[Vector]]:
    """Per waypoint, the full configurations the arm passes on its way there from the one
    before (the start `q` for the first). A free waypoint followed by linear ones whose
    lines cannot be followed from the branch the free move chose is entered in another
    branch where `traced_back` finds one from which they can; the last free waypoint's
    lines go on into `lookahead`."""
    samples: list[list[Vector]] = []
    index = 0
    while index < len(waypoints):
        waypoint = waypoints[index]
        if waypoint.motion == "linear":
            samples.append(_linear_samples(model, solver, waypoint, q, opts))
            q = samples[-1][-1]
            index += 1
            continue
        after = index + 1
        while after < len(waypoints) and waypoints[after].motion == "linear":
            after += 1
        own = waypoints[index + 1:after]
        chain = (*own, *lookahead) if after == len(waypoints) else own
        solution = solver.solve(waypoint.pose, *waypoint_tolerance(waypoint), q,
                                yaw_tolerance=float(np.radians(waypoint.yaw_tolerance_deg)))
        group: list[list[Vector]] = []
        try:
            entered = solution.q
            for linear in chain:
                group.append(_linear_samples(model, solver, linear, entered, opts))
                entered = group[-1][-1]
        except IKFailed as failure:
            other = traced_back(solver, waypoint, chain, q, opts.max_joint_jump,
                                opts.max_cartesian_step, opts.max_rotation_step)
            if other is None:
                raise failure from None
            solution_q, group = other[0], other[1]
        else:
            solution_q = solution.q
        samples.append(_free_samples(q, solution_q, solver, opts))
        samples.extend(group[:len(own)])
        q = samples[-1][-1]
        index = after
    return samples


def _linear_samples(
    model: RobotModel, solver: ArmIK, waypoint: Waypoint, q: Vector, opts: JointPathOptions
) -> list[Vector]:
    """The configurations along the straight tool line from where `q` has the tool to
    `waypoint`, every `max_cartesian_step` (points along the line stop at the tolerance;
    the waypoint itself is refined)."""
    current = model.frame_pose(q, solver.frame)
    line = tool_line(current, waypoint.pose, opts.max_cartesian_step, opts.max_rotation_step)
    if waypoint.least_pose is None:
        return follow_line(solver, line[1:], waypoint, q, opts.max_joint_jump)
    # The line may end where the arm's reach does, once past its least pose.
    least = float(np.linalg.norm(waypoint.least_pose.position - current.position))
    travelled = [float(np.linalg.norm(p.position - current.position)) for p in line]
    needed = [p for p, t in zip(line[1:], travelled[1:], strict=True) if t < least - 1e-9]
    samples = follow_line(solver, [*needed, waypoint.least_pose], waypoint, q,
                          opts.max_joint_jump)
    for pose in (p for p, t in zip(line, travelled, strict=True) if t > least + 1e-9):
        try:
            samples += follow_line(solver, [pose], waypoint, samples[-1], opts.max_joint_jump)
        except IKFailed:
            break
    return samples


def _free_samples(q: Vector, goal: Vector, solver: ArmIK, opts: JointPathOptions) -> list[Vector]:
    """The configurations of the straight joint line from `q` to `goal`, `q` left out."""
    configurations = []
    for point in joint_line(q[solver.indices], goal[solver.indices], opts.max_joint_step):
        configuration = q.copy()
        configuration[solver.indices] = point
        configurations.append(configuration)
    return configurations


def joint_line(start: Vector, end: Vector, max_step: float) -> Vector:
    """The points of the straight joint-space line from `start` to `end` [rad], `start`
    left out and `end` included, at most `max_step` [rad] apart in every joint (K x n)."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    count = max(1, int(np.ceil(float(np.max(np.abs(end - start))) / max_step)))
    fractions = np.arange(1, count + 1)[:, None] / count
    line: Vector = start + (end - start) * fractions
    return line


def tool_positions(
    model: RobotModel, start: Vector, path_joints: tuple[str, ...], points: Vector, arm: str
) -> Vector:
    """The `arm` tool-centre point's positions [m] (K x 3) at joint points (K x n) of the
    joints `path_joints`, every other joint where the full configuration `start` has it."""
    frame = model.spec.gripper(arm).tcp.name
    q = model.configuration(start).copy()
    indices = [model.index(j) for j in path_joints]
    positions = []
    for point in points:
        q[indices] = point
        positions.append(model.frame_pose(q, frame).position)
    return np.array(positions)


def _check_plan(model: RobotModel, plan: CartesianPlan) -> None:
    if plan.arm not in ARM_SIDES:
        raise JointPathError(plan.step, f"unknown arm {plan.arm!r}; known: {', '.join(ARM_SIDES)}")
    if not plan.waypoints:
        raise JointPathError(plan.step, f"{plan.skill} has no waypoints (an empty path)")
    for waypoint in plan.waypoints:
        where = f"stage {waypoint.stage!r}"
        if waypoint.motion not in MOTIONS:
            raise JointPathError(
                plan.step,
                f"{where}: unknown motion {waypoint.motion!r}; known: {', '.join(MOTIONS)}",
            )
        if waypoint.gripper not in GRIPPER_ACTIONS:
            raise JointPathError(
                plan.step,
                f"{where}: unknown gripper action "
                f"{waypoint.gripper!r}; known: {', '.join(GRIPPER_ACTIONS)}",
            )
        if not (waypoint.position_tolerance_m > 0 and waypoint.orientation_tolerance_deg > 0):
            raise JointPathError(
                plan.step,
                f"{where}: tolerances must be positive, got "
                f"{waypoint.position_tolerance_m} m and "
                f"{waypoint.orientation_tolerance_deg} deg",
            )
        if waypoint.pose.reference != model.base_link:
            raise JointPathError(
                plan.step,
                f"{where}: the pose is given in "
                f"{waypoint.pose.reference!r}, not in {model.base_link!r}",
            )
        if not (
            np.all(np.isfinite(waypoint.pose.position))
            and np.all(np.isfinite(waypoint.pose.rotation))
        ):
            raise JointPathError(plan.step, f"{where}: the pose is not finite")
        if waypoint.gripper != "keep" and waypoint.gripper_opening_m is None:
            raise JointPathError(
                plan.step, f"{where}: gripper {waypoint.gripper} without an opening"
            )


def _segment_end(waypoint: Waypoint, opts: JointPathOptions) -> SegmentEnd | None:
    if waypoint.gripper == "keep":
        if waypoint.dwell_s > 0.0:
            return SegmentEnd("keep", None, waypoint.dwell_s, waypoint.stage)
        return None
    return SegmentEnd(
        waypoint.gripper,
        waypoint.gripper_opening_m,
        max(waypoint.dwell_s, opts.min_gripper_dwell),
        waypoint.stage,
    )
