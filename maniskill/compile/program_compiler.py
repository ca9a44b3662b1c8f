"""A grounded program → one validated, timed trajectory per atomic step, with arm assignment.

Arms are assigned by reachability once per held object, from the skills' contact modes
(never their names): a step that `establish`es contact picks the free arm that can reach it
and every following step with the same object, until the step that `terminate`s contact, at
the lower cost; steps in between use the arm that holds the object; a step without a held
object (`interaction`, Press) picks a free arm for itself. An arm that holds something is
not free. Which arm, which grasp twin and whether the other arm parks first is the arm
policy's choice (`arm_policy.py`); it tries them with the step planner (`step_planner.py`,
where the cost of a run is defined), which also plans the chosen arm's steps here.

The other arm is parked when it is in the way: if the chosen candidate has the other arm
parked, the other arm moves to robot.yaml's `park` configuration first, in a straight
joint-space line, as a step of its own (`CompiledStep.parking`). An idle arm left over the
place where it let go, or at home, is in the way of an arm that reaches across the body for
a side grasp. An arm that pins something (a Press in mode pin) is busy and never parked: it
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
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.arm_policy import ArmChoice, ArmPolicy
from maniskill.compile.contact_run import contact_run
from maniskill.compile.finger_clearance import FingerClearance
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.hand_links import CAMERA_LINK, HAND_LINKS, hand_points
from maniskill.compile.joint_path import JointPath, JointSegment, joint_line, tool_positions
from maniskill.compile.palm_clearance import PalmClearance
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.compile.scene_collision import find_scene_collision
from maniskill.compile.scene_obstacles import contents_of
from maniskill.compile.step_planner import LIMIT_BAND, TASK_FAILURES, StepFailed, StepPlanner
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.torso_posture import PostureChoice, TorsoPostureChooser
from maniskill.compile.trajectory_compiler import CompiledTrajectory, CompileOptions, compile_path
from maniskill.compile.trajectory_errors import TimingFailed, UnsafeTrajectory
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.compile.world_state import WorldState
from maniskill.dsl.vocabulary import CONTACT_POINTS
from maniskill.library import SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

# The step planner's and the policy's names that callers import from here.
__all__ = [
    "LIMIT_BAND",
    "PARK_SKILL",
    "TASK_FAILURES",
    "TORSO_SKILL",
    "ArmChoice",
    "CompiledProgram",
    "CompiledStep",
    "ProgramCompiler",
    "StepFailed",
]

Vector = NDArray[np.float64]

PARK_SKILL = "Park"  # the skill name a parking move's plan and path carry
TORSO_SKILL = "Torso"  # the skill name a torso move's plan and path carry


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


def contact_points(model: RobotModel) -> dict[str, Vector]:
    """Where each point a stage may place lies in the tool frame [m] (the same for both
    arms: identical chains): the tool centre, and robot.yaml's fingertips frame."""
    gripper = model.spec.gripper(ARM_SIDES[0])
    tcp, *others = (model.frame_pose(model.home, f.name) for f in gripper.contact_frames)
    # The DSL's point names, in the order robot.yaml's contact frames come (tcp first).
    return {name: tcp.rotation.T @ (pose.position - tcp.position)
            for name, pose in zip(CONTACT_POINTS, (tcp, *others), strict=True)}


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
        # The wrist camera's side of the tool (the same for both arms: identical chains).
        camera = hand_points(model, ARM_SIDES[0])[HAND_LINKS.index(CAMERA_LINK)]
        fingers = FingerClearance(model.spec.geometry.finger_pad)
        palm = PalmClearance.of(model, ARM_SIDES[0], self.scene_options)
        self.instantiator = TemplateInstantiator(library, max_opening_m, camera, fingers, palm,
                                                 contact_points(model))
        # Whether a world without a chosen torso posture gets one (False: the torso is held
        # where the world has it).
        self.choose_torso = choose_torso
        self.postures = TorsoPostureChooser(library, model, self.instantiator, seed)
        self.planner = StepPlanner(
            library, model, self.instantiator, self.options, self.scene_options, seed
        )
        self.policy = ArmPolicy(self.planner)

    def _run(self, steps: Sequence[GroundedStep], i: int) -> list[GroundedStep]:
        """Step i's run of contact (`contact_run`)."""
        planner = self.planner
        run = contact_run([(planner.contact(s), planner.object_of(s)) for s in steps], i)
        return [steps[j] for j in run]

    def choose_arm(
        self, run: list[GroundedStep], state: WorldState, candidates: list[str]
    ) -> ArmChoice:
        """The candidate arm that reaches every step of `run` at the lowest cost (the arm
        policy's choice, from `state`).

        Raises:
            StepFailed: no candidate reaches them all (each arm's reason is given).
            CompileError: a step's template or grounding cannot be used (bad input, as
                raised: not a reason to try another arm).
        """
        return self.policy.choose(run, state, candidates)

    def _park(self, step: GroundedStep, arm: str, state: WorldState) -> CompiledStep | None:
        """The move of `arm` to its park configuration before `step` (None: it is there
        already), from `state`.

        Raises:
            StepFailed: the return fails a safety check (with `step`'s index).
        """
        started = time.perf_counter()
        move = self._straight_move(step, state, f"{arm}_arm", self.model.park_position(arm),
                                   arm, PARK_SKILL, "park", state.parked(self.model, arm))
        if move is None:
            return None
        path, plan = move
        try:
            result = compile_path(self.model, path, state.q, self.options)
        except (TimingFailed, UnsafeTrajectory) as error:
            raise StepFailed(step.index, step.skill, f"parking the {arm} arm: {error}") from error
        return CompiledStep(step, arm, plan, result, time.perf_counter() - started, parking=True)

    def _straight_move(self, step: GroundedStep, state: WorldState, group: str, there: Vector,
                       arm: str, skill: str, stage: str, after: WorldState
                       ) -> tuple[JointPath, CartesianPlan] | None:
        """The straight joint-space line of joint `group` from `state` to `there` [rad] as a
        path of one segment (its tool positions `arm`'s) and the one-waypoint plan of where
        `arm`'s tool ends, in the world `after` it (None: the joints are there already)."""
        here = state.q[list(self.model.group_indices(group))]
        if float(np.max(np.abs(there - here))) < 1e-6:
            return None
        joints = self.model.group(group)
        points = np.vstack([here, joint_line(here, there, self.options.path.max_joint_step)])
        tools = tool_positions(self.model, state.q, joints, points, arm)
        segment = JointSegment(points, (stage,) * len(points), tools, None)
        path = JointPath(step.index, skill, arm, joints, state.q, (segment,))
        end = self.model.tcp_pose(after.q, arm)
        plan = CartesianPlan(step.index, skill, arm, (Waypoint(stage, end, 1e-3, 0.1, "free"),))
        return path, plan

    def torso_move(
        self, step: GroundedStep, state: WorldState, posture: str
    ) -> CompiledStep | None:
        """The torso's move from `state` to robot.yaml's `posture` before `step`, both arms
        still (None: it is there already): a straight joint-space line, timed and validated
        (both tools in the workspace, no self-collision) and checked against the scene for
        both hands, each with what it holds carried in its tool (`_torso_scenes`).

        Raises:
            StepFailed: the move fails a check (with `step`'s index).
        """
        started = time.perf_counter()
        arm = ARM_SIDES[0]
        there = np.asarray(self.model.spec.torso_postures[posture], dtype=float)
        move = self._straight_move(step, state, "torso", there, arm, TORSO_SKILL, "torso",
                                   state.with_posture(self.model, posture))
        if move is None:
            return None
        path, plan = move
        where = f"moving the torso to {posture}"
        for side, scene in self._torso_scenes(step, state).items():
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

    def _torso_scenes(self, step: GroundedStep, state: WorldState) -> dict[str, GroundedStep]:
        """Per arm, the scene its links are checked against as the torso moves: `step`'s
        objects where `state` has them, the one the arm holds (if any) carried in its tool.
        Both arms and what they hold move with the torso, rigidly, so an object the other
        arm holds (and what stands in it) keeps its distance: it is no obstacle."""
        grounded = state.applied_to(self.model, step)
        objects = [g for g in (grounded.held, grounded.target, *grounded.obstacles)
                   if g is not None]
        moving = {g.name for g in objects if g.name in state.held}
        for holder in [g for g in objects if g.name in moving]:
            moving |= {c.name for c in contents_of(holder, tuple(objects))}
        scenes = {}
        for side in ARM_SIDES:
            carried = next((g for g in objects if state.arm_of(g.name) == side), None)
            # A carried object's contents stay among the obstacles: the check moves them
            # with it (`scene_collision`).
            inside = set() if carried is None else {
                c.name for c in contents_of(carried, tuple(objects))}
            scenes[side] = replace(grounded, held=carried, target=None, obstacles=tuple(
                g for g in objects if g.name not in moving or g.name in inside))
        return scenes

    def parked_torso_move(
        self, step: GroundedStep, state: WorldState, posture: str
    ) -> list[CompiledStep]:
        """The free arms to their park configurations, then the torso to `posture` (see
        `torso_move`): for a torso that cannot move with the arms where they are (a hand
        just over the box it let go into). An arm that holds something stays as it is.

        Raises:
            StepFailed: a move fails a check (with `step`'s index).
        """
        moves: list[CompiledStep] = []
        for arm in state.free_arms():
            parking = self._park(step, arm, state)
            if parking is not None:
                moves.append(parking)
                state = state.parked(self.model, arm)
        torso = self.torso_move(step, state, posture)
        return moves if torso is None else [*moves, torso]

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
            known = state.arm_of(self.planner.object_of(step)) or assigned.get(i)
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
                    plan, path = self.planner.plan(step, arm, state)
                result = compile_path(
                    self.model, path, state.q, self.options, {step.skill: step.artifact_hash}
                )
            except TASK_FAILURES as error:
                raise StepFailed(step.index, step.skill, str(error)) from error
            compiled.append(
                CompiledStep(grounded, arm, plan, result, time.perf_counter() - started)
            )
            state = self.planner.advance(grounded, arm, plan, result.path, state)
        return CompiledProgram(tuple(compiled), state.q.copy(), posture)
