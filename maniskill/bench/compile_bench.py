"""`msf bench compile`: grounded step → validated trajectory, on randomised synthetic scenes.

Each trial plans a task of the paper (pick into a box, pour, unscrew, press) on
cylinders placed at random within one arm's reach, grounds it synthetically
(`synthetic_grounding`), and compiles it with arm assignment. Reported: per
atomic skill the p50 and p99 compile time of the steps that compiled (arm
choice, instantiation, IK, TOPPRA timing and validation), how many steps
failed and the first reason; the paper's whole Task C; where the time goes
(each stage re-run on the compiled plans); and the TOPPRA durations against a
constant-velocity profile under the same limits.
"""

import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from maniskill.compile.joint_path import plan_joint_path
from maniskill.compile.program_compiler import PARK_SKILL, CompiledStep, ProgramCompiler
from maniskill.compile.safety import validate_trajectory
from maniskill.compile.timing import time_joint_path
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.exceptions import CompileError
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.synthetic_grounding import Cylinder, ground_program
from maniskill.plan.planner import Planner
from maniskill.robot.robot_model import RobotModel

#: The targets of the compiler issue [s].
TARGET_P50_S = 0.030
TARGET_P99_S = 0.150
TARGET_TASK_C_S = 1.5

TASK_C = (
    "Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, "
    "pick red bowl and place into box"
)


@dataclass(frozen=True)
class SkillTimes:
    """Compile times of one atomic skill's steps [ms], and its failures."""

    skill: str
    compiled: int
    failed: int
    p50_ms: float | None
    p99_ms: float | None
    first_failure: str | None


@dataclass(frozen=True)
class CompileBenchResult:
    """What `msf bench compile` measured (see the module docstring)."""

    trials: int
    skills: list[SkillTimes]
    p50_ms: float | None
    p99_ms: float | None
    breakdown_ms: dict[str, float]
    task_c_s: float | None
    task_c_failure: str | None
    toppra_duration_s: float
    constant_velocity_duration_s: float
    targets: dict[str, dict[str, object]] = field(default_factory=dict)

    def as_dict(self) -> dict[str, object]:
        """The result as plain data (for `--json`)."""
        return asdict(self)


def _tasks(rng: np.random.Generator) -> list[tuple[str, list[Cylinder]]]:
    side = float(rng.choice([-1.0, 1.0]))

    def spot(radius: float, height: float, name: str, y_min: float = 0.08) -> Cylinder:
        return Cylinder(
            name,
            float(rng.uniform(0.34, 0.48)),
            side * float(rng.uniform(y_min, 0.22)),
            radius,
            height,
        )

    lego = spot(float(rng.uniform(0.015, 0.025)), float(rng.uniform(0.03, 0.05)), "red lego",
                y_min=0.14)  # clear of the box by at least 5 cm
    box = Cylinder("brown box", float(rng.uniform(0.36, 0.46)), side * 0.0, 0.07, 0.07)
    # Pouring needs a side grasp, which these arms reach only across the body: the cup near
    # the middle line, the box 17-21 cm to one side and a little ahead (docs/compiler.md,
    # "Side grasps", with how often pours compile elsewhere).
    cup = Cylinder(
        "bead cup",
        float(rng.uniform(0.38, 0.44)),
        side * float(rng.uniform(0.0, 0.06)),
        0.035,
        float(rng.uniform(0.07, 0.10)),
    )
    pour_box = Cylinder(
        "brown box",
        float(rng.uniform(0.46, 0.54)),
        side * float(rng.uniform(0.17, 0.21)),
        0.07,
        0.07,
    )
    bottle = spot(0.03, float(rng.uniform(0.08, 0.11)), "screw bottle")
    button = spot(0.02, 0.03, "push button")
    return [
        ("pick the red lego into the brown box", [lego, box]),
        ("pour the bead cup into the brown box", [cup, pour_box]),
        ("unscrew the cap of the screw bottle", [bottle]),
        ("press the push button", [button]),
    ]


def _task_c_objects() -> list[Cylinder]:
    # A layout the R1-Lite can do (docs/compiler.md, "Task C"): the legos on the left, where
    # the left arm takes them top-down into the cup; the cup on the middle line, where the
    # left arm also reaches it from the side across the body; the box 14 cm from it, inside
    # that arm's reach with a level tool (to pour) and the right arm's reach top-down (for
    # the bowl); the red lego and its bowl on the right. Every gap leaves the 14 cm-wide
    # hand room beside each object.
    return [
        Cylinder("yellow lego", 0.46, 0.25, 0.02, 0.04),
        Cylinder("blue lego", 0.36, 0.24, 0.02, 0.04),
        Cylinder("red lego", 0.48, -0.32, 0.02, 0.04),
        Cylinder("cup", 0.42, 0.0, 0.035, 0.09),
        Cylinder("red bowl", 0.34, -0.26, 0.06, 0.05),
        Cylinder("box", 0.52, -0.10, 0.07, 0.08),
    ]


def _percentile(values: list[float], q: float) -> float | None:
    return round(float(np.percentile(values, q)) * 1000.0, 2) if values else None


def run_compile_bench(
    library: SkillLibrary,
    model: RobotModel,
    trials: int = 20,
    seed: int = 0,
    progress: Callable[[int], None] | None = None,
) -> CompileBenchResult:
    """Runs the benchmark (see the module docstring)."""
    rng = np.random.default_rng(seed)
    planner = Planner(library)
    agent = OfflineAgent()
    compiler = ProgramCompiler(library, model, CompileOptions(), seed=seed)
    times: dict[str, list[float]] = {}
    failures: dict[str, list[str]] = {}
    compiled_steps: list[CompiledStep] = []
    with tempfile.TemporaryDirectory(prefix="msf-bench-") as tmp:
        root = Path(tmp)
        for trial in range(trials):
            for instruction, cylinders in _tasks(rng):
                program = planner.plan(instruction)
                objects = {c.name: c for c in cylinders}
                steps, _ = ground_program(program, library, objects, agent, root)
                try:
                    result = compiler.compile(steps)
                except CompileError as error:
                    failed = next(
                        (s.skill for s in steps if f"step {s.index} " in str(error)), steps[0].skill
                    )
                    failures.setdefault(failed, []).append(str(error))
                    continue
                for step in result.steps:
                    # A parking move is the other arm's, not one of the paper's skills.
                    skill = PARK_SKILL if step.parking else step.step.skill
                    times.setdefault(skill, []).append(step.seconds)
                compiled_steps.extend(result.steps)
            if progress is not None:
                progress(trial + 1)
        task_c_s: float | None = None
        task_c_failure: str | None = None
        program = planner.plan(TASK_C)
        objects = {c.name: c for c in _task_c_objects()}
        steps, _ = ground_program(program, library, objects, agent, root)
        started = time.perf_counter()
        try:
            compiler.compile(steps)
            task_c_s = round(time.perf_counter() - started, 3)
        except CompileError as error:
            task_c_failure = str(error)
    all_times = [t for skill, values in times.items() if skill != PARK_SKILL for t in values]
    skills = [
        SkillTimes(
            skill,
            len(times.get(skill, [])),
            len(failures.get(skill, [])),
            _percentile(times.get(skill, []), 50),
            _percentile(times.get(skill, []), 99),
            failures[skill][0] if failures.get(skill) else None,
        )
        for skill in sorted(set(times) | set(failures))
    ]
    p50, p99 = _percentile(all_times, 50), _percentile(all_times, 99)
    breakdown = _breakdown(model, compiled_steps[:40])
    toppra = sum(s.compiled.trajectory.duration for s in compiled_steps)
    constant = sum(s.compiled.constant_velocity.duration for s in compiled_steps)
    targets: dict[str, dict[str, object]] = {
        "p50_ms": {
            "target": TARGET_P50_S * 1000,
            "measured": p50,
            "met": p50 is not None and p50 <= TARGET_P50_S * 1000,
        },
        "p99_ms": {
            "target": TARGET_P99_S * 1000,
            "measured": p99,
            "met": p99 is not None and p99 <= TARGET_P99_S * 1000,
        },
        "task_c_s": {
            "target": TARGET_TASK_C_S,
            "measured": task_c_s,
            "met": task_c_s is not None and task_c_s <= TARGET_TASK_C_S,
        },
    }
    return CompileBenchResult(
        trials,
        skills,
        p50,
        p99,
        breakdown,
        task_c_s,
        task_c_failure,
        round(toppra, 3),
        round(constant, 3),
        targets,
    )


def _breakdown(model: RobotModel, steps: list[CompiledStep]) -> dict[str, float]:
    """Mean time [ms] of each stage, re-run on compiled plans."""
    totals = {"joint_path_ik": 0.0, "timing_toppra": 0.0, "validation": 0.0}
    for step in steps:
        start = step.compiled.path.start
        t0 = time.perf_counter()
        path = plan_joint_path(model, step.plan, start)
        t1 = time.perf_counter()
        trajectory = time_joint_path(model, path)
        t2 = time.perf_counter()
        validate_trajectory(model, trajectory, start)
        t3 = time.perf_counter()
        totals["joint_path_ik"] += t1 - t0
        totals["timing_toppra"] += t2 - t1
        totals["validation"] += t3 - t2
    count = max(len(steps), 1)
    return {k: round(v / count * 1000.0, 2) for k, v in totals.items()}
