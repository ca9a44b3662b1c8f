"""A grounded program → one validated, timed trajectory per atomic step, with arm assignment.

Arms are assigned by reachability once per held object, from the skills'
contact modes (never their names): a step that `establish`es contact picks the
free arm that can reach it and every following step with the same object,
until the step that `terminate`s contact, at the lower cost; steps in between
use the arm that holds the object; a step without a held object (`interaction`,
Press) picks a free arm for itself. An arm that holds something is not free.

Cost of an arm for a run of steps: the joint travel of its joint paths [rad],
plus, at every joint waypoint, how far each joint has come into the last
`LIMIT_BAND` rad before its limits, divided by the band (so a path that grazes
its limits costs up to one extra radian per joint waypoint).

The other arm is parked when it is in the way: if a candidate arm's run fails
on a self-collision with the other arm (free or holding), it is planned again
with the other arm at robot.yaml's `park` configuration (pulled back to its
own side), the move there added to its cost. If it wins, the other arm moves
there first, in a straight joint-space line, as a step of its own
(`CompiledStep.parking`). An idle arm left over the place where it let go, or
at home, is in the way of an arm that reaches across the body for a side grasp.
An arm that pins something (a Press in mode pin) is busy and never parked: it
stands where it is, an obstacle that does not move, until its rule ends.

The torso holds one posture through a program (`torso_posture.py`): compiling from a world
whose posture is not chosen yet, the compiler chooses it from all the steps it is given and
moves the torso there first, in a straight joint-space line with both arms still, as a step
of its own (`CompiledStep.torso`); the runtime chooses it itself, from the whole program,
before the first step, and hands the compiler worlds that hold it.

The compiler keeps no world of its own: it compiles from a `WorldState`, the
runtime's read-only copy of the execution state Φ (the measured joints, what
each arm holds), and looks ahead by making new states from it, so that later
steps see a held object where the tool has carried it.
"""

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.clear_path import ensure_clear
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.contact_run import contact_run
from maniskill.compile.finger_clearance import FingerClearance, PadsOffObject
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.joint_path import (
    JointPath,
    JointSegment,
    joint_line,
    plan_joint_path,
    tool_positions,
)
from maniskill.compile.scene_collision import (
    CAMERA_LINK,
    HAND_LINKS,
    SceneCheckOptions,
    find_scene_collision,
    hand_points,
    intended_contacts,
)
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.torso_posture import PostureChoice, TorsoPostureChooser
from maniskill.compile.trajectory_compiler import CompiledTrajectory, CompileOptions, compile_path
from maniskill.compile.trajectory_errors import IKFailed, IKStatus, TimingFailed, UnsafeTrajectory
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.dsl.symbolic_state import ArmFacts, apply_skill
from maniskill.exceptions import CompileError
from maniskill.library import SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

PARK_SKILL = "Park"  # the skill name a parking move's plan and path carry
TORSO_SKILL = "Torso"  # the skill name a torso move's plan and path carry
LIMIT_BAND = 0.3  # [rad]

#: The failures of the task itself (exit code 2): what a step's arm choice may pass over.
#: Any other `CompileError` (a template or grounding that cannot be used) is bad input.
TASK_FAILURES = (IKFailed, TimingFailed, UnsafeTrajectory, CollisionRisk, PadsOffObject)


class _Costlier(Exception):
    """A candidate arm's run stopped early: its cost so far already exceeds the best."""

    def __init__(self, cost: float) -> None:
        self.cost = cost
        super().__init__(f"costs at least {cost:.2f}")


@dataclass(frozen=True)
class _Try:
    """One failed try of an arm: where (`where`) and why (an error, put into words only when
    shown: a collision's time is worked out then)."""

    where: str
    why: CompileError | str


def _said(tries: "list[_Try]") -> str:
    return "; then ".join(f"{t.where}{t.why}" for t in tries)


def _touches(error: CompileError, arm: str) -> bool:
    """Whether `error` is a self-collision with a link of `arm` (the other arm in the way)."""
    return isinstance(error, IKFailed) and any(
        link.startswith(f"{arm}_") for pair in error.collisions for link in pair
    )


class StepFailed(CompileError):
    """A step the robot cannot do: no arm reaches it, or its trajectory fails a check.

    Exit code 2: the input was valid, the task failed (at `step`, with its `cause`).
    """

    exit_code = 2

    def __init__(self, step: int, skill: str, cause: str) -> None:
        self.step, self.skill, self.cause = step, skill, cause
        super().__init__(f"step {step} ({skill}) failed: {cause}")


@dataclass(frozen=True, eq=False)
class CompiledStep:
    """One atomic step: the arm that runs it, its Cartesian plan and its trajectory."""

    step: GroundedStep
    arm: str
    plan: CartesianPlan
    compiled: CompiledTrajectory
    seconds: float = 0.0  # wall time to compile it, arm choice included [s]
    parking: bool = False  # the other arm's move to park before `step`, not the step itself
    torso: bool = False  # the torso's move to the program's posture (`parking` too), both arms
    # still (`arm` is the arm whose tool the backend records)


@dataclass(frozen=True, eq=False)
class CompiledProgram:
    """Every step's trajectory, in order, the configuration the program ends in, and the
    torso posture chosen for it (None: the world's was held)."""

    steps: tuple[CompiledStep, ...]
    final: Vector
    posture: PostureChoice | None = None


@dataclass(frozen=True, eq=False)
class ArmChoice:
    """The arm (and grasp twin, None for the least wrist turn) chosen for a run of steps,
    with each candidate's cost (None: unreachable) and why the others could not do it."""

    arm: str
    flip: int | None
    costs: dict[str, float | None]
    tries: dict[str, "list[_Try]"]
    plans: dict[int, tuple[CartesianPlan, JointPath]] = field(default_factory=dict)
    park_other: bool = False  # the plans need the other arm parked first

    @property
    def reasons(self) -> dict[str, str]:
        """Why each arm that was not chosen could not do it, one line per arm."""
        return {arm: _said(tries) for arm, tries in self.tries.items() if tries}


class ProgramCompiler:
    """Compiles grounded programs for one library and robot model."""

    def __init__(
        self,
        library: SkillLibrary,
        model: RobotModel,
        options: CompileOptions | None = None,
        seed: int = 0,
        max_opening_m: float = 0.1,
        scene_options: SceneCheckOptions | None = None,
        choose_torso: bool = True,
    ) -> None:
        self.library = library
        self.model = model
        self.options = options or CompileOptions()
        self.seed = seed
        self.scene_options = scene_options or SceneCheckOptions()
        # The arm links before the last joint, per arm (a grasp's twin moves none of them).
        self._upper = {arm: frozenset(f"{arm}_arm_link{k}" for k in range(1, 6))
                       for arm in ARM_SIDES}
        # The wrist camera's side of the tool (the same for both arms: identical chains).
        camera = hand_points(model, ARM_SIDES[0])[HAND_LINKS.index(CAMERA_LINK)]
        fingers = FingerClearance(model.spec.geometry.finger_pad)
        self.instantiator = TemplateInstantiator(library, max_opening_m, camera, fingers)
        # Whether a world without a chosen torso posture gets one (False: the torso is held
        # where the world has it).
        self.choose_torso = choose_torso
        self.postures = TorsoPostureChooser(library, model, self.instantiator, seed)

    def _contact(self, step: GroundedStep) -> str:
        return self.library.atomic_skill(step.skill).contact

    def _object(self, step: GroundedStep) -> str | None:
        geometry = step.held or step.target
        return geometry.name if geometry else None

    def _run(self, steps: Sequence[GroundedStep], i: int) -> list[GroundedStep]:
        """Step i's run of contact (`contact_run`)."""
        run = contact_run([(self._contact(s), self._object(s)) for s in steps], i)
        return [steps[j] for j in run]

    def _rng(self, step: GroundedStep) -> np.random.Generator:
        return np.random.default_rng([self.seed, step.index])

    def _plan(
        self, step: GroundedStep, arm: str, state: WorldState, flip: int | None = None
    ) -> tuple[CartesianPlan, JointPath]:
        step = state.applied_to(self.model, step)
        tcp = self.model.tcp_pose(state.q, arm)
        shoulder = self.model.frame_pose(state.q, f"{arm}_arm_link1").position
        plan = self.instantiator.instantiate(step, arm, tcp, self._rng(step), flip, shoulder)
        path = plan_joint_path(self.model, plan, state.q, self.options.path)
        # Clear of the table and the other objects: clearance waypoints where a free move
        # sweeps through something, else CollisionRisk (so arm choice skips that arm).
        q = state.q
        return ensure_clear(
            self.model,
            plan,
            path,
            step,
            lambda p: plan_joint_path(self.model, p, q, self.options.path),
            self.scene_options,
            intended_contacts(self.library, step),
        )

    def _advance(
        self, step: GroundedStep, arm: str, plan: CartesianPlan, path: JointPath, state: WorldState
    ) -> WorldState:
        """The world after the step: the arm's joints at the path's end, and what it holds."""
        q = state.q.copy()
        q[[self.model.index(j) for j in path.joint_names]] = path.end
        after = state.with_q(q)
        contact = self._contact(step)
        name = self._object(step)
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

    def _cost(self, paths: list[JointPath]) -> float:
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

    def choose_arm(
        self, run: list[GroundedStep], state: WorldState, candidates: list[str]
    ) -> ArmChoice:
        """The candidate arm that reaches every step of `run` at the lowest cost.

        Raises:
            StepFailed: no candidate reaches them all (each arm's reason is given).
            CompileError: a step's template or grounding cannot be used (bad input, as
                raised: not a reason to try another arm).
        """
        costs: dict[str, float | None] = {}
        reasons: dict[str, list[_Try]] = {}
        choices: dict[str, tuple[int | None, bool, dict[int, tuple[CartesianPlan, JointPath]]]] = {}
        best: float | None = None
        for arm in self._nearest_first(run[0], state, candidates):
            other = next(a for a in ARM_SIDES if a != arm)
            parked = state.parked(self.model, other)
            # The other arm stays where it is unless it is in the way; then it parks, if it
            # is not parked already.
            worlds = [(False, state)]
            # An arm that pins something stands where it is: it is never parked.
            may_park = not np.allclose(parked.q, state.q) and other not in state.pinning
            blocked = False
            # Plans made with the other arm where it was, by (twin, place in the run): the
            # parked world reuses those still clear with the other arm out of the way.
            made: dict[tuple[int | None, int], tuple[CartesianPlan, JointPath]] = {}
            while worlds:
                park, world = worlds.pop(0)
                # The least-turn grasp first; its twin only when it fails (a later wrist turn
                # out of range, or the wrist camera of a side grasp touching the table).
                flips: list[int | None] = [None]
                while flips:
                    flip = flips.pop(0)
                    trial = world
                    paths: list[JointPath] = []
                    plans: dict[int, tuple[CartesianPlan, JointPath]] = {}
                    extra = self._travel(state, parked, other) if park else 0.0
                    try:
                        for number, step in enumerate(run):
                            reused = self._reusable(made.get((flip, number)), step, arm, trial)
                            if reused is not None and park:
                                plan, path = reused
                            else:
                                plan, path = self._plan(
                                    step, arm, trial, flip if number == 0 else None
                                )
                            if not park:
                                made[(flip, number)] = (plan, path)
                            if number == 0 and flip is None and plan.grasp_flip is not None:
                                flips = [1 - plan.grasp_flip]  # the twin, should this fail
                            trial = self._advance(step, arm, plan, path, trial)
                            paths.append(path)
                            plans[step.index] = (plan, path)
                            # Costs only add up: once past the best arm's, this one cannot win.
                            partial = self._cost(paths) + extra
                            if best is not None and partial >= best and number < len(run) - 1:
                                raise _Costlier(partial)
                    except _Costlier as stopped:
                        costs[arm] = stopped.cost
                        reasons[arm] = [
                            _Try(
                                "",
                                f"costs at least {stopped.cost:.2f} after step {step.index}, "
                                f"more than {best:.2f}",
                            )
                        ]
                        worlds.clear()
                        break
                    except TASK_FAILURES as error:
                        where = f"step {step.index} ({step.skill}): "
                        if park:
                            where = f"with the {other} arm parked, {where}"
                        reasons.setdefault(arm, []).append(_Try(where, error))
                        if _touches(error, other):
                            blocked = True
                            if may_park and not park:
                                break  # the other arm is in the way: park it, not a twin
                        flips = self._twins_after(error, run, arm, world, flip, flips)
                        continue
                    cost = self._cost(paths) + extra
                    costs[arm], choices[arm] = cost, (flip, park, plans)
                    best = cost if best is None else min(best, cost)
                    reasons.pop(arm, None)
                    worlds.clear()
                    break
                if arm not in costs and blocked and may_park and not park:
                    worlds.append((True, parked))
            costs.setdefault(arm, None)
        reachable = {a: c for a, c in costs.items() if c is not None and a in choices}
        if not reachable:
            tried = (
                "; ".join(f"{a}: {_said(reasons[a])}" for a in ARM_SIDES if reasons.get(a))
                or "no arm is free"
            )
            first = run[0]
            raise StepFailed(
                first.index,
                first.skill,
                f"no free arm can do it on {self._object(first)} and the steps that keep "
                f"that object; {tried}",
            )
        arm = min(reachable, key=lambda a: reachable[a])
        flip, park, plans = choices[arm]
        return ArmChoice(arm, flip, costs, reasons, plans, park)

    def _reusable(
        self,
        made: tuple[CartesianPlan, JointPath] | None,
        step: GroundedStep,
        arm: str,
        state: WorldState,
    ) -> tuple[CartesianPlan, JointPath] | None:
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
        found = find_scene_collision(
            self.model, moved, now, plan, self.scene_options, intended_contacts(self.library, now)
        ).collision
        return None if found is not None else (plan, moved)

    def _twins_after(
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
        of reach; when the grasp itself failed before it chose a twin, the other one."""
        if isinstance(error, CollisionRisk) and error.link in self._upper[arm]:
            return []
        unreachable = isinstance(error, IKFailed) and error.status is IKStatus.NOT_CONVERGED
        if (
            flip is None
            and not pending
            and self._contact(run[0]) == "establish"
            and not unreachable
        ):
            first_try = self._first_twin(run[0], arm, world)
            return [0, 1] if first_try is None else [1 - first_try]
        return pending

    def _first_twin(self, step: GroundedStep, arm: str, state: WorldState) -> int | None:
        """The grasp twin `step` takes when none is asked for (None: it cannot say)."""
        try:
            step = state.applied_to(self.model, step)
            tcp = self.model.tcp_pose(state.q, arm)
            shoulder = self.model.frame_pose(state.q, f"{arm}_arm_link1").position
            plan = self.instantiator.instantiate(step, arm, tcp, self._rng(step), None, shoulder)
        except CompileError:
            return None
        return plan.grasp_flip

    def _nearest_first(self, step: GroundedStep, state: WorldState, arms: list[str]) -> list[str]:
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

    def _travel(self, before: WorldState, after: WorldState, arm: str) -> float:
        indices = list(self.model.group_indices(f"{arm}_arm"))
        return float(np.abs(after.q[indices] - before.q[indices]).sum())

    def _park(self, step: GroundedStep, arm: str, state: WorldState) -> CompiledStep | None:
        """The move of `arm` to its park configuration before `step` (None: it is there
        already), from `state`.

        Raises:
            StepFailed: the return fails a safety check (with `step`'s index).
        """
        started = time.perf_counter()
        indices = list(self.model.group_indices(f"{arm}_arm"))
        here, park = state.q[indices], self.model.park_position(arm)
        if float(np.max(np.abs(park - here))) < 1e-6:
            return None
        joints = self.model.group(f"{arm}_arm")
        points = np.vstack([here, joint_line(here, park, self.options.path.max_joint_step)])
        tools = tool_positions(self.model, state.q, joints, points, arm)
        segment = JointSegment(points, ("park",) * len(points), tools, None)
        path = JointPath(step.index, PARK_SKILL, arm, joints, state.q, (segment,))
        parked_tool = self.model.tcp_pose(state.parked(self.model, arm).q, arm)
        plan = CartesianPlan(
            step.index, PARK_SKILL, arm, (Waypoint("park", parked_tool, 1e-3, 0.1, "free"),)
        )
        try:
            result = compile_path(self.model, path, state.q, self.options)
        except (TimingFailed, UnsafeTrajectory) as error:
            raise StepFailed(step.index, step.skill, f"parking the {arm} arm: {error}") from error
        return CompiledStep(step, arm, plan, result, time.perf_counter() - started, parking=True)

    def torso_move(
        self, step: GroundedStep, state: WorldState, posture: str
    ) -> CompiledStep | None:
        """The torso's move from `state` to robot.yaml's `posture` before `step`, both arms
        still (None: it is there already): a straight joint-space line, timed and validated
        (both tools in the workspace, no self-collision) and checked against the scene for
        both hands.

        Raises:
            StepFailed: the move fails a check (with `step`'s index).
        """
        started = time.perf_counter()
        indices = list(self.model.group_indices("torso"))
        here = state.q[indices]
        there = np.asarray(self.model.spec.torso_postures[posture], dtype=float)
        if float(np.max(np.abs(there - here))) < 1e-6:
            return None
        joints = self.model.group("torso")
        points = np.vstack([here, joint_line(here, there, self.options.path.max_joint_step)])
        arm = ARM_SIDES[0]
        tools = tool_positions(self.model, state.q, joints, points, arm)
        segment = JointSegment(points, ("torso",) * len(points), tools, None)
        path = JointPath(step.index, TORSO_SKILL, arm, joints, state.q, (segment,))
        end = self.model.tcp_pose(state.with_posture(self.model, posture).q, arm)
        plan = CartesianPlan(
            step.index, TORSO_SKILL, arm, (Waypoint("torso", end, 1e-3, 0.1, "free"),)
        )
        where = f"moving the torso to {posture}"
        # Nothing is held yet: the step's objects are obstacles like the others.
        scene = replace(step, held=None, target=None, obstacles=tuple(
            g for g in (step.held, step.target, *step.obstacles) if g is not None))
        for side in ARM_SIDES:
            hit = find_scene_collision(self.model, replace(path, arm=side), scene, None,
                                       self.scene_options).collision
            if hit is not None:
                raise StepFailed(step.index, step.skill, f"{where}: {hit.link} comes "
                                 f"{hit.distance * 1e3:.1f} mm from {hit.obstacle}")
        try:
            result = compile_path(self.model, path, state.q, self.options)
        except (TimingFailed, UnsafeTrajectory) as error:
            raise StepFailed(step.index, step.skill, f"{where}: {error}") from error
        seconds = time.perf_counter() - started
        return CompiledStep(step, arm, plan, result, seconds, parking=True, torso=True)

    def compile(
        self, steps: Sequence[GroundedStep], world: WorldState | None = None
    ) -> CompiledProgram:
        """Compiles `steps` in order from `world` (default: home, nothing held; the runtime
        passes its copy of Φ). An arm holding an object is not free for another one; the
        held object's grounded points are taken as carried by its tool.

        Raises:
            CompileError: a step no arm can do, or one whose trajectory fails (IKFailed,
                TimingFailed, UnsafeTrajectory carry their evidence).
        """
        state = world or WorldState.at_start(self.model)
        compiled: list[CompiledStep] = []
        posture = None
        if state.posture is None and self.choose_torso and steps:
            posture = self.postures.choose(steps, state)
            move = self.torso_move(steps[0], state, posture.posture)
            if move is not None:
                compiled.append(move)
            state = state.with_posture(self.model, posture.posture)
        assigned: dict[int, str] = {}
        prepared: dict[int, tuple[CartesianPlan, JointPath]] = {}
        for i, step in enumerate(steps):
            started = time.perf_counter()
            known = state.arm_of(self._object(step)) or assigned.get(i)
            if known is None:
                run = self._run(steps, i)
                choice = self.choose_arm(run, state, state.free_arms())
                for later in range(i, i + len(run)):
                    assigned[later] = choice.arm
                # The winning arm's plans were made from the very states the program will
                # be in (same steps, same seeds): reuse them instead of planning again.
                prepared.update(choice.plans)
                known = choice.arm
                if choice.park_other:
                    other = next(a for a in ARM_SIDES if a != known)
                    parking = self._park(step, other, state)
                    if parking is not None:
                        compiled.append(parking)
                        state = state.parked(self.model, other)
            arm = known
            grounded = state.applied_to(self.model, step)
            try:
                if step.index in prepared:
                    plan, path = prepared.pop(step.index)
                else:
                    plan, path = self._plan(step, arm, state)
                result = compile_path(
                    self.model, path, state.q, self.options, {step.skill: step.artifact_hash}
                )
            except TASK_FAILURES as error:
                raise StepFailed(step.index, step.skill, str(error)) from error
            compiled.append(
                CompiledStep(grounded, arm, plan, result, time.perf_counter() - started)
            )
            state = self._advance(grounded, arm, plan, result.path, state)
        return CompiledProgram(tuple(compiled), state.q.copy(), posture)
