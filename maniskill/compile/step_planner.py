"""One step of a contact run planned for one arm from a `WorldState`, and what it leaves.

The step planner is what the arm policy (`arm_policy.py`) tries candidates with and what the
program compiler plans the chosen arm's steps with: a step's Cartesian plan and joint path
(clear of the scene), the world after it, the cost of a run's paths, whether a plan made with
the other arm elsewhere still holds, and which grasp twins are still worth a try.

Cost of a run: the joint travel of its joint paths [rad], plus, at every joint waypoint, how
far each joint has come into the last `LIMIT_BAND` rad before its limits, divided by the band
(so a path that grazes its limits costs up to one extra radian per joint waypoint).
"""

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.clear_path import ensure_clear
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.finger_clearance import PadsOffObject
from maniskill.compile.grasp_pose import NoApproach
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.joint_path import JointPath, plan_joint_path
from maniskill.compile.palm_clearance import PalmOnObject
from maniskill.compile.scene_check_records import SceneCheckOptions, intended_contacts
from maniskill.compile.scene_collision import find_scene_collision
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.compile.trajectory_errors import IKFailed, IKStatus, TimingFailed, UnsafeTrajectory
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.dsl.symbolic_state import ArmFacts, apply_skill
from maniskill.exceptions import CompileError
from maniskill.library import SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

LIMIT_BAND = 0.3  # [rad]

#: The failures of the task itself (exit code 2): what a step's arm choice may pass over.
#: Any other `CompileError` (a template or grounding that cannot be used) is bad input.
TASK_FAILURES = (IKFailed, TimingFailed, UnsafeTrajectory, CollisionRisk, PadsOffObject,
                 PalmOnObject, NoApproach)

#: A step's Cartesian plan and the joint path that follows it.
PlannedStep = tuple[CartesianPlan, JointPath]


class StepFailed(CompileError):
    """A step the robot cannot do: no arm reaches it, or its trajectory fails a check.

    Exit code 2: the input was valid, the task failed (at `step`, with its `cause`).
    """

    exit_code = 2

    def __init__(self, step: int, skill: str, cause: str) -> None:
        self.step, self.skill, self.cause = step, skill, cause
        super().__init__(f"step {step} ({skill}) failed: {cause}")


class StepPlanner:
    """Plans single steps for one library and robot model, from the world it is given."""

    def __init__(
        self,
        library: SkillLibrary,
        model: RobotModel,
        instantiator: TemplateInstantiator,
        options: CompileOptions,
        scene_options: SceneCheckOptions,
        seed: int,
    ) -> None:
        self.library, self.model, self.instantiator = library, model, instantiator
        self.options, self.scene_options, self.seed = options, scene_options, seed
        # The arm links before the last joint, per arm (a grasp's twin moves none of them).
        self._upper = {arm: frozenset(f"{arm}_arm_link{k}" for k in range(1, 6))
                       for arm in ARM_SIDES}

    def contact(self, step: GroundedStep) -> str:
        """The step's skill's contact mode (`establish`, `keep`, `terminate`, ...)."""
        return self.library.atomic_skill(step.skill).contact

    def object_of(self, step: GroundedStep) -> str | None:
        """The name of the object the step holds, else of its target (None: neither)."""
        geometry = step.held or step.target
        return geometry.name if geometry else None

    def _rng(self, step: GroundedStep) -> np.random.Generator:
        return np.random.default_rng([self.seed, step.index])

    def plan(
        self, step: GroundedStep, arm: str, state: WorldState, flip: int | None = None,
        lookahead: tuple[Waypoint, ...] = (),
    ) -> PlannedStep:
        """`step` planned for `arm` from `state`, with grasp twin `flip` (None: the least
        wrist turn); `lookahead`: the next step's leading lines, which the arm must be able
        to follow from where this step leaves it (`plan_joint_path`).

        Raises:
            CompileError: one of `TASK_FAILURES` (the arm cannot do it), or bad input.
        """
        seen, plan = self._instantiated(step, arm, state, flip)
        try:
            return self._cleared(seen, plan, state, lookahead)
        except IKFailed as first:
            # Out of reach with the sampled stand-offs, lifts and carries: the same classes'
            # least offsets keep the arm nearer and lower (a tall object's far stand-off);
            # where that fails too, the evidence is the sampled plan's.
            _, least = self._instantiated(step, arm, state, flip, least_offsets=True)
            try:
                return self._cleared(seen, least, state, lookahead)
            except IKFailed:
                raise first from None

    def leading_lines(self, step: GroundedStep, arm: str, state: WorldState
                      ) -> tuple[Waypoint, ...]:
        """The straight tool lines of `step`'s first stage when planned for `arm` from
        `state` (none where that stage starts with a free move): what the branch the step
        is entered in must allow; the stages after follow on from there."""
        _, plan = self._instantiated(step, arm, state, None)
        lines: list[Waypoint] = []
        for waypoint in plan.waypoints:
            if waypoint.motion != "linear" or waypoint.stage != plan.waypoints[0].stage:
                break
            lines.append(waypoint)
        return tuple(lines)

    def _instantiated(self, step: GroundedStep, arm: str, state: WorldState, flip: int | None,
                      least_offsets: bool = False) -> tuple[GroundedStep, CartesianPlan]:
        """`step` as `state` has left the scene, and its Cartesian plan for `arm` from where
        `state` has the tool."""
        step = state.applied_to(self.model, step)
        tcp = self.model.tcp_pose(state.q, arm)
        shoulder = self.model.frame_pose(state.q, f"{arm}_arm_link1").position
        plan = self.instantiator.instantiate(step, arm, tcp, self._rng(step), flip, shoulder,
                                             least_offsets=least_offsets,
                                             opening_m=state.opening(self.model, arm))
        return step, plan

    def _cleared(self, step: GroundedStep, plan: CartesianPlan, state: WorldState,
                 lookahead: tuple[Waypoint, ...] = ()) -> PlannedStep:
        """The joint path of `plan` from `state`, made clear of the scene."""
        path = plan_joint_path(self.model, plan, state.q, self.options.path, lookahead)
        # Clear of the table and the other objects: clearance waypoints where a free move
        # sweeps through something, else CollisionRisk (so arm choice skips that arm).
        q = state.q
        return ensure_clear(
            self.model,
            plan,
            path,
            step,
            lambda p: plan_joint_path(self.model, p, q, self.options.path, lookahead),
            self.scene_options,
            intended_contacts(self.library, step, state.pinning),
        )

    def advance(
        self, step: GroundedStep, arm: str, plan: CartesianPlan, path: JointPath, state: WorldState
    ) -> WorldState:
        """The world after the step: the arm's joints at the path's end, its fingers where
        the step's gripper actions leave them (`_fingers_after`), and what it holds."""
        q = state.q.copy()
        q[[self.model.index(j) for j in path.joint_names]] = path.end
        self._fingers_after(q, step, arm, plan)
        after = state.with_q(q)
        contact = self.contact(step)
        name = self.object_of(step)
        if contact == "establish" and step.held is not None:
            close = next((w for w in plan.waypoints if w.gripper == "close"), None)
            if close is not None:
                after = after.after_grasp(step.held.name, HeldObject(arm, close.pose, step.held))
        elif contact == "terminate" and name is not None and name in state.held:
            opened = next((w for w in plan.waypoints if w.gripper == "open"), None)
            tool = opened.pose if opened is not None else self.model.tcp_pose(q, arm)
            after = after.after_release(name, tool)
        elif step.target is not None and name is not None and name in state.held:
            after = after.over_target(name)
        return self._pins(step, arm, after)

    def _fingers_after(self, q: Vector, step: GroundedStep, arm: str, plan: CartesianPlan
                       ) -> None:
        """Sets `arm`'s finger joints in `q` (in place) where the plan's last gripper action
        leaves them: an open at its opening, a close on a held object where the pads stop on
        it (the plan's grip width, else the contacts' span), a close on nothing at its
        opening. The steps after are checked with the fingers so (an arm carrying a bowl by
        its rim has them 5 mm apart, not open as before the grasp: tilted with the rim
        pinch, the open fingers reached 13 mm lower)."""
        actions = [w for w in plan.waypoints if w.gripper in ("open", "close")]
        if not actions:
            return
        last = actions[-1]
        opening = last.gripper_opening_m
        if last.gripper == "close" and step.held is not None:
            left, right = step.keypoint("grasp_left"), step.keypoint("grasp_right")
            opening = plan.grip_width_m
            if opening is None and left is not None and right is not None:
                opening = float(np.linalg.norm(left.position - right.position))
        if opening is None:
            return
        gripper = self.model.spec.gripper(arm)
        for joint, value in zip(gripper.fingers, gripper.finger_positions(opening), strict=True):
            q[self.model.index(joint)] = value

    def _pins(self, step: GroundedStep, arm: str, world: WorldState) -> WorldState:
        """`world` with `arm` pinning what its stages leave it touching without holding it
        (a Press that pins): busy from then on, standing where it is."""
        skill = self.library.atomic_skill(step.skill)
        objects = {role: g.name for role, g in (("held", step.held), ("target", step.target))
                   if g is not None}
        facts, _ = apply_skill(ArmFacts(holds="", touches="", closed=False), skill, step.mode,
                               objects)
        pinning = {k: v for k, v in world.pinning.items() if k != arm}
        if facts.touches and not facts.holds:
            pinning[arm] = facts.touches
        return replace(world, pinning=pinning)

    def cost(self, paths: list[JointPath]) -> float:
        """The cost of a run's joint paths, in order (see the module's docstring)."""
        lower, upper = self.model.lower, self.model.upper
        cost = 0.0
        for path in paths:
            indices = [self.model.index(j) for j in path.joint_names]
            for segment in path.segments:
                points = segment.waypoints
                cost += float(np.abs(np.diff(points, axis=0)).sum())
                room = np.minimum(points - lower[indices], upper[indices] - points)
                cost += float(np.clip(LIMIT_BAND - room, 0.0, None).sum() / LIMIT_BAND)
        return cost

    def reusable(
        self, made: PlannedStep | None, step: GroundedStep, arm: str, state: WorldState
    ) -> PlannedStep | None:
        """A plan made for `arm` from the same joints, with the other arm elsewhere, if it is
        still clear of the scene and of the robot where `state` has the other arm."""
        if made is None:
            return None
        plan, path = made
        indices = list(self.model.group_indices(f"{arm}_arm"))
        if not np.allclose(path.start[indices], state.q[indices]):
            return None
        moved = replace(path, start=state.q.copy())
        q = state.q.copy()
        for segment in moved.segments:
            for point in segment.waypoints:
                q[indices] = point
                if self.model.self_collisions(q, arm):
                    return None
        now = state.applied_to(self.model, step)
        intended = intended_contacts(self.library, now, state.pinning)
        found = find_scene_collision(
            self.model, moved, now, plan, self.scene_options, intended
        ).collision
        return None if found is not None else (plan, moved)

    def twins_after(
        self,
        error: CompileError,
        run: list[GroundedStep],
        arm: str,
        world: WorldState,
        flip: int | None,
        pending: list[int | None],
    ) -> list[int | None]:
        """The grasp twins still worth trying after a try with twin `flip` failed on
        `error` (`pending`: those already queued). A twin turns only the last joint half a
        turn: it cannot help when the links before that joint collide or the grasp is out
        of reach; when the grasp itself failed before it chose a twin, the other one. Once
        a grasp that may lean either way has no twin left, its other lean's two
        (`OTHER_LEAN`), which move the whole arm."""
        twins = self._twins_after(error, run, arm, world, flip, pending)
        if not twins and self.contact(run[0]) == "establish":
            return list(self.instantiator.other_lean(run[0], flip))
        return twins

    def _twins_after(self, error: CompileError, run: list[GroundedStep], arm: str,
                     world: WorldState, flip: int | None, pending: list[int | None]
                     ) -> list[int | None]:
        if isinstance(error, CollisionRisk) and error.link in self._upper[arm]:
            return []
        unreachable = isinstance(error, IKFailed) and error.status is IKStatus.NOT_CONVERGED
        if (
            flip is None
            and not pending
            and self.contact(run[0]) == "establish"
            and not unreachable
        ):
            first_try = self._first_twin(run[0], arm, world)
            return [0, 1] if first_try is None else [first_try ^ 1]
        return pending

    def _first_twin(self, step: GroundedStep, arm: str, state: WorldState) -> int | None:
        """The grasp twin `step` takes when none is asked for (None: it cannot say)."""
        try:
            step = state.applied_to(self.model, step)
            tcp = self.model.tcp_pose(state.q, arm)
            shoulder = self.model.frame_pose(state.q, f"{arm}_arm_link1").position
            plan = self.instantiator.instantiate(step, arm, tcp, self._rng(step), None, shoulder,
                                                 opening_m=state.opening(self.model, arm))
        except CompileError:
            return None
        return plan.grasp_flip

    def nearest_first(self, step: GroundedStep, state: WorldState, arms: list[str]) -> list[str]:
        """`arms`, the one whose tool is nearest the step's object first (so that the other
        is more often stopped early as costlier; the choice does not depend on the order)."""
        geometry = step.held or step.target
        if geometry is None:
            return list(arms)
        centre = geometry.centroid
        return sorted(
            arms,
            key=lambda a: float(np.linalg.norm(self.model.tcp_pose(state.q, a).position - centre)),
        )

    def travel(self, before: WorldState, after: WorldState, arm: str) -> float:
        """The joint travel of `arm` from `before` to `after` [rad]."""
        indices = list(self.model.group_indices(f"{arm}_arm"))
        return float(np.abs(after.q[indices] - before.q[indices]).sum())
