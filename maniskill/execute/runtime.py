"""Algorithm 1 of the paper: plan → fill → for each atomic step: ground it from a fresh
observation → check its pre-conditions → compile → validate → execute → check its
post-conditions → update Φ.

Before the first step the torso takes the program's posture and holds it; where a contact
run fails to compile there between calls (before a call's first step, or any step with both
hands free) and no arm pins anything, it moves to the first other posture in which the run
compiles, carrying what the hands hold (`torso_keeper.py`; `RunOutcome.torso` records the
posture, why, and every move after it).

Look-ahead stays: at each step the rest of its contact run (Grasp … Release) is grounded
from the same observation and compiled from the measured configuration and Φ, so the arm
is chosen for the whole run; only the step itself (after any parking move of the other
arm) is executed, and the next step starts again from what was measured. Any failure ends
the run with a `RunFailure` naming the step, the stage and its evidence.
"""

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from maniskill.backends.backend import Backend, ExecutionFailed, StepExecution
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.contact_run import contact_run
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import CompiledStep, ProgramCompiler, StepFailed
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.compile.trajectory_errors import UnsafeTrajectory
from maniskill.dsl.symbolic_state import ArmFacts, apply_skill
from maniskill.execute.execution_state import ExecutionState
from maniskill.execute.object_names import SceneObjects
from maniskill.execute.predicates import (
    ConditionValue,
    PredicateContext,
    check_implemented,
    evaluate,
)
from maniskill.execute.run_failure import RunFailure, Stage
from maniskill.execute.run_judge import TaskJudge, judge_for, resolve_calls
from maniskill.execute.step_trace import StepTrace, grounding_summary, trajectory_summary
from maniskill.execute.torso_keeper import TorsoKeeper
from maniskill.fill.agent import Agent
from maniskill.fill.filler import DEFAULT_ROOT, FillResult
from maniskill.fill.program_filler import fill_program
from maniskill.library import ConditionDef, SkillLibrary
from maniskill.perception.grounder import (
    Grounder,
    Grounding,
    GroundingFailed,
    GroundingRequest,
)
from maniskill.plan.planner import Planner
from maniskill.plan.program import AtomicStep, Program
from maniskill.robot.robot_model import RobotModel
from maniskill.sim.scene_spec import SceneSpec

#: Called as each step enters a stage: (step index, skill, stage).
StageListener = Callable[[int, str, Stage], None]


@dataclass(frozen=True)
class RunOptions:
    """The seed of the compiler's sampled offsets, the ablation (`a2`: the agents fill
    without the meta-skill context; `a1`: the grounder is not shown the contract), where
    artifacts are cached, the compiler's options, and whether to fill every step
    again (`refill`: overwrite what is cached, even an invalid file)."""

    seed: int = 0
    ablation: str = "none"
    artifacts: Path = DEFAULT_ROOT
    compile: CompileOptions = field(default_factory=CompileOptions)
    refill: bool = False


@dataclass(frozen=True, eq=False)
class RunOutcome:
    """What a run did: its program, the judge, every step's trace, the failure (None: every
    step's conditions held), the final Φ and the torso posture (None: not reached)."""

    program: Program
    names: dict[str, str]
    judge: TaskJudge
    steps: tuple[StepTrace, ...]
    failure: RunFailure | None
    state: ExecutionState
    torso: dict[str, object] | None = None


def _compile_failure(index: int, skill: str, error: StepFailed) -> RunFailure:
    """The task failed at step `index` (no arm reaches it, a check refused it): exit 2,
    said once; a later step's failure is named as that step's."""
    cause = error.__cause__
    stage = Stage.VALIDATE if isinstance(cause, UnsafeTrajectory) else Stage.COMPILE
    evidence = error.cause if error.step == index else str(error)
    return RunFailure(index, skill, stage, evidence)


def _deferrable(error: StepFailed, steps: list[GroundedStep], call_starts: frozenset[int],
                may_move_torso: bool) -> tuple[int, str] | None:
    """Where `steps` may be cut so that the first one still goes, and why: the position of
    the later step that failed, where the next look may change that (its scene check found
    the object it carries, as grounded before the first step moved it, too near the scene;
    or it begins a call, where the torso may move to another posture first); None for a
    failure of the first step, or of a later one that no look can change."""
    upto = next((k for k, s in enumerate(steps) if s.index == error.step), None)
    if upto is None or upto == 0:
        return None
    cause, held = error.__cause__, steps[upto].held
    if isinstance(cause, CollisionRisk) and held is not None and cause.link == held.name:
        return upto, "the carried object as seen before this step"
    if may_move_torso and error.step in call_starts and not isinstance(cause, UnsafeTrajectory):
        return upto, "a call's first step, where the torso may move first"
    return None


def _contact_width(grounding: Grounding) -> float | None:
    left, right = grounding.step.keypoint("grasp_left"), grounding.step.keypoint("grasp_right")
    if left is None or right is None:
        return None
    return float(np.linalg.norm(left.position - right.position))


class Runtime:
    """Runs instructions in one scene, on one backend, with one grounder and agent.

    Raises (constructor):
        UnimplementedPredicate: the library declares a predicate the runtime lacks.
    """

    def __init__(self, library: SkillLibrary, model: RobotModel, backend: Backend,
                 grounder: Grounder, agent: Agent, scene: SceneSpec, objects: SceneObjects,
                 options: RunOptions | None = None,
                 on_stage: StageListener | None = None) -> None:
        check_implemented(library)
        self.library, self.model, self.backend = library, model, backend
        self.grounder, self.agent, self.scene, self.objects = grounder, agent, scene, objects
        self.options = options or RunOptions()
        self.on_stage = on_stage or (lambda index, skill, stage: None)
        self.planner = Planner(library)
        self.compiler = ProgramCompiler(library, model, self.options.compile,
                                        seed=self.options.seed)
        self.finger_force = model.spec.control.fingers.force
        self.table_height = model.spec.workspace.table_height

    def prepare(self, instruction: str) -> tuple[Program, dict[str, str], TaskJudge]:
        """Plans `instruction`, resolves its objects and finds its judge.

        Raises:
            PlanError: the planner refuses it.
            ObjectNameError: it names an object the scene lacks or cannot tell apart.
        """
        program = self.planner.plan(instruction, self.objects.matching)
        names = resolve_calls(program.calls, self.objects)
        judge = judge_for(program, names, self.scene, self.objects, self.planner.plan)
        return program, names, judge

    def fill(self, program: Program) -> list[FillResult]:
        """Every step's artifact (cached). Raises: FillError."""
        # A1 changes only what the grounder is shown: it runs the method's artifacts.
        ablation = "none" if self.options.ablation == "a1" else self.options.ablation
        return fill_program(program, self.library, self.agent, self.options.artifacts,
                            ablation, refill=self.options.refill)

    def measured(self, state: ExecutionState) -> ExecutionState:
        """Φ with the joints, openings and efforts the backend measures now."""
        backend = self.backend
        return state.with_measured(backend.joint_positions(), backend.gripper_openings(),
                                   backend.finger_efforts())

    def run(self, program: Program, names: dict[str, str], judge: TaskJudge,
            fills: list[FillResult]) -> RunOutcome:
        """Executes `program` step by step (see the module docstring); a failure ends it."""
        backend = self.backend
        state = ExecutionState.initial(backend.joint_positions(), backend.gripper_openings())
        state = self.measured(state)
        traces: list[StepTrace] = []
        torso = TorsoKeeper(self.compiler, backend, self.model, self.measured)
        try:
            skill = program.atomic[0].skill if program.atomic else ""
            state = torso.hold(self._grounded_from(program, 0, names, fills, state), state,
                               skill)
        except RunFailure as failure:
            return RunOutcome(program, names, judge, (), failure, state, torso.record)
        for index, atomic in enumerate(program.atomic):
            free = self._torso_may_move(atomic, state)
            traces.append(StepTrace.start(index, atomic, fills[index]))
            while True:  # once, or again after the torso moved (a fresh trace)
                try:
                    state = self._step(program, index, names, fills, state, traces[-1])
                    break
                except RunFailure as failure:
                    moved = None
                    # A run that does not compile, or an object out of reach, in the
                    # posture held: another may serve.
                    if free and failure.step == index and (
                            failure.stage == Stage.COMPILE or failure.posture_bound):
                        free = False  # the torso moves at most once per step
                        moved = self._other_posture(program, index, names, fills, state,
                                                    torso, failure)
                    if moved is None:
                        traces[-1].failure = failure.as_dict()
                        return RunOutcome(program, names, judge, tuple(traces), failure,
                                          state, torso.record)
                    state, traces[-1] = moved, StepTrace.start(index, atomic, fills[index])
        return RunOutcome(program, names, judge, tuple(traces), None, state, torso.record)

    def _torso_may_move(self, atomic: AtomicStep, state: ExecutionState) -> bool:
        """Whether the torso may move before `atomic`: between calls (its call's first step,
        or any step with both hands free) and with no arm pinning an object (a pin holds
        only while the arm stands still)."""
        if state.world(self.model).pinning:
            return False
        return atomic.index == 0 or len(state.free_arms()) == len(state.arms)

    def _other_posture(self, program: Program, index: int, names: dict[str, str],
                       fills: list[FillResult], state: ExecutionState, torso: TorsoKeeper,
                       failure: RunFailure) -> ExecutionState | None:
        """Φ with the torso where step `index`'s contact run compiles, after it failed in
        the posture held (`failure`: to compile, or on reach; `TorsoKeeper.rescue`); None
        where none serves."""
        steps = self._grounded_from(program, index, names, fills, state)
        run = self._contact_run(program, index)
        ahead = [s for s in steps if s.index in run]
        if len(ahead) != len(run):
            return None
        # Φ grounded as these steps are: a held object's geometry and the tool pose it was
        # seen at go together (an older pair would move the fresh points a second time).
        seen = {g.name: g for s in steps for g in (s.held, s.target, *s.obstacles)
                if g is not None}
        return torso.rescue(ahead, steps, state.with_grounded(seen), failure)

    def _grounded_from(self, program: Program, start: int, names: dict[str, str],
                       fills: list[FillResult], state: ExecutionState) -> list[GroundedStep]:
        """The steps from `start` on that one observation grounds (the others are reported
        by the step loop when it gets there)."""
        observation = self.backend.observe()
        steps = []
        for index in range(start, len(program.atomic)):
            try:
                steps.append(self.grounder.ground(self.request(program, index, names, fills),
                                                  observation, state).step)
            except GroundingFailed:
                continue
        return steps

    def request(self, program: Program, index: int, names: dict[str, str],
                fills: list[FillResult]) -> GroundingRequest:
        """What the grounder is asked for step `index`: its artifact, its roles' scene ids
        (`names`: object name → id) and the ablation."""
        atomic = program.atomic[index]
        held = names.get(atomic.held) if atomic.held else None
        target = names.get(atomic.target) if atomic.target else None
        if atomic.held is None:  # Press(target) acts on its target, filled as its object
            held, target = None, target
        return GroundingRequest(index, atomic, fills[index].document, held, target,
                                withhold_contract=self.options.ablation == "a1")

    def _contact_run(self, program: Program, index: int) -> range:
        """Step `index`'s run of contact (`contact_run`: up to the step ending contact)."""
        return contact_run([(self.library.atomic_skill(s.skill).contact, s.held or s.target)
                            for s in program.atomic], index)

    def _conditions(self, conditions: tuple[ConditionDef, ...], request: GroundingRequest,
                    ctx: PredicateContext) -> list[ConditionValue]:
        roles = self._roles(request)
        return [evaluate(c, self.library.predicates[c.predicate], roles, ctx)
                for c in conditions if c.applies(request.atomic.mode)]

    @staticmethod
    def _roles(request: GroundingRequest) -> dict[str, str | None]:
        if request.atomic.held is None:  # a skill of `target` alone
            return {"target": request.target}
        return {"held": request.held, "target": request.target}

    def _ground(self, program: Program, run: range, names: dict[str, str],
                fills: list[FillResult], state: ExecutionState) -> list[Grounding]:
        observation = self.backend.observe()
        try:
            return [self.grounder.ground(self.request(program, j, names, fills), observation,
                                         state) for j in run]
        except GroundingFailed as error:
            step = program.atomic[error.step]
            raise RunFailure(error.step, step.skill, Stage.GROUND, str(error)) from error

    def _compile(self, program: Program, index: int, groundings: list[Grounding],
                 state: ExecutionState, trace: StepTrace | None = None) -> list[CompiledStep]:
        skill = program.atomic[index].skill
        steps = [g.step for g in groundings]
        world = state.world(self.model)
        try:
            compiled = self.compiler.compile(steps, world)
        except StepFailed as error:
            starts = frozenset(k for k, a in enumerate(program.atomic) if a.index == 0)
            # Where the torso may move before this step, the runtime tries that first, for
            # the whole run (`_other_posture`): a later call's start is no reason to go on.
            later_torso = not world.pinning and not self._torso_may_move(
                program.atomic[index], state)
            deferred = _deferrable(error, steps, starts, later_torso)
            if deferred is None:
                raise _compile_failure(index, skill, error) from error
            # A later step failed where the next look may change it: what the hand
            # carries, seen before this step moves it, may not keep that shape (a limp
            # rope's ends hang back onto the table as it rises); at a call's first step
            # the torso may move first. That step is compiled again from the look after
            # this one; this one goes if the steps before that one compile.
            upto, why = deferred
            if trace is not None:
                trace.deferred = {"step": error.step, "why": why, "evidence": error.cause}
            try:
                compiled = self.compiler.compile(steps[:upto], world)
            except StepFailed as again:
                raise _compile_failure(index, skill, again) from again
        # Any other CompileError is bad input (a template the compiler cannot read): it
        # keeps its own exit code 1.
        ahead: list[CompiledStep] = []
        for step in compiled.steps:
            ahead.append(step)
            if not step.parking:
                break
        return ahead

    def _step(self, program: Program, index: int, names: dict[str, str],
              fills: list[FillResult], state: ExecutionState, trace: StepTrace) -> ExecutionState:
        atomic = program.atomic[index]
        skill = self.library.atomic_skill(atomic.skill)
        request = self.request(program, index, names, fills)

        self.on_stage(index, atomic.skill, Stage.GROUND)
        with trace.timed(Stage.GROUND):
            run = self._contact_run(program, index)
            groundings = self._ground(program, run, names, fills, state)
            grounding = groundings[0]
            seen = [g for g in (grounding.step.held, grounding.step.target,
                                *grounding.step.obstacles) if g is not None]
            state = state.with_grounded({g.name: g for g in seen})
        trace.grounding = grounding_summary(grounding)

        self.on_stage(index, atomic.skill, Stage.PRE)
        with trace.timed(Stage.PRE):
            arm = state.run_arm.get(index) or state.holder(request.held)
            ctx = PredicateContext(state, arm, self.model, self.finger_force, self.table_height)
            pre = self._conditions(skill.pre, request, ctx)
        trace.pre = [v.as_dict() for v in pre]
        failed = [v for v in pre if not v.value]
        if failed:
            raise RunFailure(index, atomic.skill, Stage.PRE, "; ".join(
                f"{v.condition} is false: {v.evidence}" for v in failed),
                posture_bound=all(v.posture_bound for v in failed))

        self.on_stage(index, atomic.skill, Stage.COMPILE)
        with trace.timed(Stage.COMPILE):
            ahead = self._compile(program, index, groundings, state, trace)
        own = ahead[-1]
        state = state.with_run_arm(run, own.arm)
        trace.trajectory = trajectory_summary(ahead)

        self.on_stage(index, atomic.skill, Stage.EXECUTE)
        # The fingers may stop as wide as the object lies between the pads as the compiler
        # placed them (a sloped wall is wider there than at its contacts).
        contact, grip = _contact_width(grounding), own.plan.grip_width_m
        widths = [w for w in (contact, grip) if w is not None]
        width = max(widths) if widths else None
        executions: list[StepExecution] = []
        with trace.timed(Stage.EXECUTE):
            for step in ahead:
                try:
                    executions.append(self.backend.execute(step, width))
                except ExecutionFailed as error:
                    trace.execution = {"failed": str(error)}
                    raise RunFailure(index, atomic.skill, Stage.EXECUTE, str(error)) from error
        trace.execution = executions[-1].as_dict()
        trace.execution["parking_s"] = round(sum(e.duration for e in executions[:-1]), 4)
        state = self._update(state, own, request, contact, grip)

        self.on_stage(index, atomic.skill, Stage.POST)
        with trace.timed(Stage.POST):
            planned = state.q.copy()
            planned[[self.model.index(j) for j in own.compiled.path.joint_names]] = \
                own.compiled.path.end
            ctx = PredicateContext(state, own.arm, self.model, self.finger_force,
                                   self.table_height, planned, executions[-1].fingertip_path)
            post = self._conditions(skill.post, request, ctx)
        trace.post = [v.as_dict() for v in post]
        trace.state = state.as_dict()
        failed = [v for v in post if not v.value]
        if failed:
            raise RunFailure(index, atomic.skill, Stage.POST, "; ".join(
                f"{v.condition} is false: {v.evidence}" for v in failed))
        return state

    def _update(self, state: ExecutionState, step: CompiledStep, request: GroundingRequest,
                contact: float | None, grip: float | None) -> ExecutionState:
        """Φ after `step` ran: what its gripper events did, what its stages declare it
        touches from then on (a Press that pins stays in contact), then what is measured."""
        before = state.arms[step.arm]
        for event in step.compiled.trajectory.gripper_events:
            if event.action == "close" and request.held is not None:
                state = state.with_grasp(event.arm, request.held,
                                         contact if contact is not None else grip or 0.0, grip)
            elif event.action == "open" and state.arms[event.arm].holds is not None:
                tool = self.model.tcp_pose(self.backend.joint_positions(), event.arm)
                state = state.with_release(event.arm, tool.position)
        objects = {k: v for k, v in self._roles(request).items() if v is not None}
        facts = ArmFacts(holds=before.holds or "", touches=before.touches or "",
                         closed=before.holds is not None)
        after, _ = apply_skill(facts, self.library.atomic_skill(request.atomic.skill),
                               request.atomic.mode, objects)
        state = state.with_touch(step.arm, after.touches or None)
        return self.measured(state)
