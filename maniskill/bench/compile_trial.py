"""One trial of `msf bench compile`: a suite task on one seeded layout of its scene,
grounded by the oracle on the initial world and compiled open-loop from home.

Every step is grounded on the world as it was laid out (nothing has moved: no step is
executed), then the whole program is compiled at once, as `ProgramCompiler.compile(steps,
world)` does in the runtime, from `WorldState.at_start` (home, nothing held). What a step
costs is its `CompiledStep.seconds` (arm choice, instantiation, IK, clearance, TOPPRA and
validation).

A failure (a step the oracle cannot ground, or a `CompileError`) fails the task. Its step
and the steps of its contact run before it are missed (the runtime grounds and compiles a
run before it moves, so none of them would have run); the steps after it are not reached.
The steps before that run are timed by compiling the program up to the run (the same
seeded computation as in the failed attempt: runs never cross it).
"""

import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass

from maniskill.compile.contact_run import contact_run
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import PARK_SKILL, CompiledStep, ProgramCompiler
from maniskill.compile.world_state import WorldState
from maniskill.eval.suite_tasks import SuiteTask
from maniskill.exceptions import CompileError
from maniskill.execute.object_names import SceneObjects
from maniskill.execute.run_judge import resolve_calls
from maniskill.fill.agent import Agent
from maniskill.fill.program_filler import fill_program
from maniskill.library import SkillLibrary
from maniskill.perception.grounder import GroundingFailed, GroundingRequest
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.plan.planner import Planner
from maniskill.plan.program import Program
from maniskill.resources import data_dir
from maniskill.robot.robot_model import RobotModel

#: A missed step's time [s]: it sorts after every step that compiled.
MISSED = math.inf


@dataclass(frozen=True)
class TrialSetup:
    """What every trial shares: the library, the robot, the planner and the agent (which
    reads the shipped artifacts)."""

    library: SkillLibrary
    model: RobotModel
    planner: Planner
    agent: Agent


@dataclass(frozen=True, eq=False)
class TaskTrial:
    """One task on one layout: each attempted step's (skill, seconds; `MISSED` when it
    failed), parking moves as `PARK_SKILL`; whether the whole program compiled, the
    seconds of the whole attempt (to the failure, where it failed), the failure's first
    line and its step, the steps never reached, and the steps that compiled."""

    task: SuiteTask
    seed: int
    atomic_steps: int
    times: tuple[tuple[str, float], ...]
    compiled: bool
    seconds: float
    failure: str | None
    failed_step: int | None
    not_reached: tuple[str, ...]
    steps: tuple[CompiledStep, ...]


def first_line(error: Exception) -> str:
    """The first line of an error's message."""
    return str(error).splitlines()[0] if str(error) else type(error).__name__


def normalised(line: str) -> str:
    """`line` with every number as N, so that layouts count together."""
    return re.sub(r"-?\d+(\.\d+)?", "N", line)


def failure_causes(failure: str) -> list[str]:
    """Why each arm gave up in a failure: the kind of its last try's error (its words
    before the details, numbers as N); a failure that is no arm's, its own kind."""
    def kind(text: str) -> str:
        text = re.sub(r"^(with the \w+ arm parked, )?(step \d+( \(\w+\))?( failed)?: )*", "",
                      text)
        cuts = [i for i in (text.find(m) for m in (" for the ", " in step ", ": ")) if i > 0]
        return normalised(text[:min(cuts)] if cuts else text)

    tries = re.split(r"; (?:left|right): ", failure.split("that object; ", 1)[-1])
    if "that object; " not in failure:
        return [kind(failure)]
    tries[0] = re.sub(r"^(left|right): ", "", tries[0])
    return [kind(t.split("; then ")[-1]) for t in tries]


def _run_starts(library: SkillLibrary, program: Program) -> list[int]:
    """The start of each step's contact run (the runtime's and the compiler's runs)."""
    modes = [(library.atomic_skill(s.skill).contact, s.held or s.target)
             for s in program.atomic]
    starts, start = [0] * len(modes), 0
    while start < len(modes):
        run = contact_run(modes, start)
        for j in run:
            starts[j] = start
        start = run.stop
    return starts


def _ground(setup: TrialSetup, grounder: OracleGrounder, program: Program,
            objects: SceneObjects) -> tuple[list[GroundedStep], GroundingFailed | None]:
    """Every step grounded on the initial world, as `Runtime.request` asks for it, up to
    the first the oracle cannot ground."""
    names = resolve_calls(program.calls, objects)
    fills = fill_program(program, setup.library, setup.agent, data_dir("skills") / "filled")
    grounded: list[GroundedStep] = []
    for index, atomic in enumerate(program.atomic):
        held = names.get(atomic.held) if atomic.held else None
        target = names.get(atomic.target) if atomic.target else None
        request = GroundingRequest(index, atomic, fills[index].document, held, target)
        try:
            grounded.append(grounder.ground(request, None, None).step)
        except GroundingFailed as error:
            return grounded, error
    return grounded, None


def _failed_at(error: CompileError) -> int:
    """The step a compile error names (`StepFailed`, `GroundingInvalid`), else the first."""
    step = getattr(error, "step", None)
    return step if isinstance(step, int) else 0


def run_trial(setup: TrialSetup, task: SuiteTask, seed: int, grounder: OracleGrounder,
              objects: SceneObjects) -> TaskTrial:
    """Grounds and compiles `task` on the layout `grounder` sees (see the module
    docstring); the compiler is seeded with the layout's `seed`, as the runtime's is.

    Raises:
        PlanError, ObjectNameError, FillError: the suite task itself is bad input.
    """
    program = setup.planner.plan(task.instruction, objects.matching)
    grounded, refused = _ground(setup, grounder, program, objects)
    compiler = ProgramCompiler(setup.library, setup.model, seed=seed)
    world = WorldState.at_start(setup.model)
    starts = _run_starts(setup.library, program)
    failure: Exception | None = refused
    failed = None if refused is None else refused.step
    end = len(grounded) if failed is None else starts[failed]
    attempt_s: float | None = None
    compiled: Sequence[CompiledStep] = ()
    while end > 0:
        started = time.perf_counter()
        try:
            compiled = compiler.compile(grounded[:end], world).steps
        except CompileError as error:
            failure, failed = error, _failed_at(error)
            end = starts[failed]
            attempt_s = time.perf_counter() - started if attempt_s is None else attempt_s
            continue
        attempt_s = time.perf_counter() - started if attempt_s is None else attempt_s
        break
    skills = [s.skill for s in program.atomic]
    times = [(PARK_SKILL if s.parking else s.step.skill, s.seconds) for s in compiled]
    if failed is not None:
        times += [(skill, MISSED) for skill in skills[starts[failed]:failed + 1]]
    return TaskTrial(
        task, seed, len(skills), tuple(times), failure is None, attempt_s or 0.0,
        None if failure is None else first_line(failure), failed,
        tuple(skills[failed + 1:]) if failed is not None else (), tuple(compiled))
