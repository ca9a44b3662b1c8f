"""`msf bench compile`: the paper's suite tasks, grounded by the oracle on their own scenes
and compiled to validated trajectories.

Trials are every task of the suites (`examples/instructions/paper_suites.yaml`) on its
scene built by the scene's own sampler at layout seeds 0..n-1: no layout is chosen
because it compiles. Each is planned, filled from the shipped artifacts, grounded by the
oracle and compiled open-loop from home (`compile_trial`). Later steps are grounded on the
initial world (the objects where they were laid out, nothing executed), so this measures
the compiler, not closed-loop execution.

Reported: the share of tasks whose whole program compiled, per suite and per task; per
atomic skill the p50 and p99 compile time [ms] over every attempted step, where a failed
step (and its contact run before it) counts as a miss: its time is +inf, and the
percentile is the nearest-rank one (the ceil(q n)-th smallest of n), so p50 reads
"missed" when more than half the attempted steps failed and p99 when more than 1 % did;
the failures counted by their first line with numbers as N, and why each arm gave up;
Task C's whole-program time per layout (`long_horizon_task_c`); the three targets met or
MISSED; where the time goes and TOPPRA against constant velocity, on the steps that
compiled.
"""

import math
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Literal

from maniskill.bench.compile_trial import (
    MISSED,
    TaskTrial,
    TrialSetup,
    failure_causes,
    normalised,
    run_trial,
)
from maniskill.compile.joint_path import plan_joint_path
from maniskill.compile.program_compiler import PARK_SKILL, CompiledStep
from maniskill.compile.safety import validate_trajectory
from maniskill.compile.timing import time_joint_path
from maniskill.eval.suite_tasks import SuiteTask, load_suite_tasks
from maniskill.exceptions import SuiteError
from maniskill.execute.object_names import SceneObjects
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.plan.planner import Planner
from maniskill.robot.robot_model import RobotModel
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

#: The targets of the compiler issue [s].
TARGET_P50_S = 0.030
TARGET_P99_S = 0.150
TARGET_TASK_C_S = 1.5
#: The suites' Task C: its scene.
TASK_C_SCENE = "long_horizon_task_c"
#: Compiled steps re-run stage by stage for "where the time goes".
BREAKDOWN_STEPS = 40
#: The commonest failures the text summary prints (`--json` has them all).
SHOWN_FAILURES = 10

#: A percentile: a number, "missed" (it falls on a failed step), None (nothing attempted).
Percentile = float | Literal["missed"] | None


def percentile(values: Sequence[float], q: float, scale: float = 1.0) -> Percentile:
    """The nearest-rank `q` percentile of `values` (the ceil(q/100 n)-th smallest), times
    `scale` and rounded to 3 places; "missed" where it is a miss (`MISSED`)."""
    if not values:
        return None
    value = sorted(values)[max(math.ceil(q / 100.0 * len(values)), 1) - 1]
    return "missed" if math.isinf(value) else round(value * scale, 3)


@dataclass(frozen=True)
class SkillTimes:
    """One atomic skill's attempted steps: compiled, missed, never reached (after a
    failure), and the p50/p99 [ms] over the attempted ones (misses as +inf)."""

    skill: str
    attempted: int
    compiled: int
    missed: int
    not_reached: int
    p50_ms: Percentile
    p99_ms: Percentile


@dataclass(frozen=True)
class SuccessRate:
    """Tasks (task x layout) whose whole program compiled, of those tried."""

    name: str
    tried: int
    compiled: int

    @property
    def rate(self) -> float:
        """compiled / tried."""
        return round(self.compiled / self.tried, 4) if self.tried else 0.0


@dataclass(frozen=True)
class TaskCTimes:
    """Task C on each layout: its whole-program compile time [s] (to the failure, where
    it failed), whether it compiled; p50 and slowest over the layouts with a failed one
    as +inf; the first failures."""

    atomic_steps: int
    seconds: list[float]
    compiled: list[bool]
    p50_s: Percentile
    max_s: Percentile
    failures: list[str]


@dataclass(frozen=True)
class CompileBenchResult:
    """What `msf bench compile` measured (see the module docstring)."""

    seeds: int
    suites: list[str]
    per_suite: list[SuccessRate]
    per_task: list[SuccessRate]
    total: SuccessRate
    skills: list[SkillTimes]
    p50_ms: Percentile
    p99_ms: Percentile
    failures: dict[str, int]
    causes: dict[str, int]
    task_c: TaskCTimes | None
    breakdown_ms: dict[str, float]
    toppra_duration_s: float
    constant_velocity_duration_s: float
    targets: dict[str, dict[str, object]] = field(default_factory=dict)

    def as_dict(self) -> dict[str, object]:
        """The result as plain data (for `--json`; every number finite)."""
        data = asdict(self)
        for key, rows in (("per_suite", self.per_suite), ("per_task", self.per_task)):
            data[key] = [{**asdict(r), "rate": r.rate} for r in rows]
        data["total"] = {**asdict(self.total), "rate": self.total.rate}
        return data


def select_tasks(suites: Sequence[str] | None = None,
                 tasks: Sequence[str] | None = None) -> list[SuiteTask]:
    """The suite tasks of `suites` (default: all), only `tasks` (by name) if given.

    Raises:
        SuiteError: an unknown suite or task (the known ones listed).
    """
    every = load_suite_tasks()
    known_suites = list(dict.fromkeys(t.suite for t in every))
    for name in suites or ():
        if name not in known_suites:
            raise SuiteError(f"unknown suite '{name}'; known: {', '.join(known_suites)}")
    chosen = [t for t in every if not suites or t.suite in suites]
    known_tasks = list(dict.fromkeys(t.task for t in chosen))
    for name in tasks or ():
        if name not in known_tasks:
            raise SuiteError(f"unknown task '{name}'; known: {', '.join(known_tasks)}")
    return [t for t in chosen if not tasks or t.task in tasks]


def run_trials(setup: TrialSetup, tasks: Sequence[SuiteTask], seeds: int,
               progress: Callable[[str], None] | None = None) -> list[TaskTrial]:
    """Every task at layout seeds 0..`seeds`-1, each scene built once per seed (its tasks
    grounded on it); `progress` is told each layout as it starts ("scene seed k (i/n)").

    Raises:
        SceneFileError, LayoutError: a shipped scene that cannot be built.
    """
    objects = load_object_library()
    by_scene: dict[str, list[SuiteTask]] = {}
    for task in tasks:
        by_scene.setdefault(task.scene, []).append(task)
    trials: list[TaskTrial] = []
    gripper = setup.model.spec.gripper("left").max_opening
    table = setup.model.spec.workspace.table_height
    for number, (name, mine) in enumerate(by_scene.items()):
        spec = load_scene_spec(find_scene(name), objects)
        names = SceneObjects(spec.name, {p.id: objects.get(p.object) for p in spec.objects})
        for seed in range(seeds):
            if progress is not None:
                progress(f"{name} seed {seed} ({number * seeds + seed + 1}/"
                         f"{len(by_scene) * seeds})")
            grounder = OracleGrounder(build_scene(spec, seed, objects), table, gripper)
            trials += [run_trial(setup, task, seed, grounder, names) for task in mine]
    return trials


def run_compile_bench(library: SkillLibrary, model: RobotModel, seeds: int = 5,
                      suites: Sequence[str] | None = None, tasks: Sequence[str] | None = None,
                      progress: Callable[[str], None] | None = None) -> CompileBenchResult:
    """Runs the benchmark (see the module docstring) on `suites` (default: all), only
    `tasks` where given, at layout seeds 0..`seeds`-1. Task C is measured where it is
    among the tasks run.

    Raises:
        SuiteError: an unknown suite or task.
        SceneFileError, LayoutError: a shipped scene that cannot be built.
    """
    chosen = select_tasks(suites, tasks)
    setup = TrialSetup(library, model, Planner(library), OfflineAgent())
    trials = run_trials(setup, chosen, seeds, progress)
    return summarise(trials, seeds, list(dict.fromkeys(t.suite for t in chosen)), model)


def _rates(trials: Sequence[TaskTrial], key: Callable[[TaskTrial], str]) -> list[SuccessRate]:
    names = list(dict.fromkeys(key(t) for t in trials))
    return [SuccessRate(n, sum(key(t) == n for t in trials),
                        sum(key(t) == n and t.compiled for t in trials)) for n in names]


def _skill_times(trials: Sequence[TaskTrial]) -> list[SkillTimes]:
    times: dict[str, list[float]] = {}
    unreached: Counter[str] = Counter(s for t in trials for s in t.not_reached)
    for trial in trials:
        for skill, seconds in trial.times:
            times.setdefault(skill, []).append(seconds)
    return [SkillTimes(skill, len(values), sum(not math.isinf(v) for v in values),
                       sum(math.isinf(v) for v in values), unreached[skill],
                       percentile(values, 50, 1000.0), percentile(values, 99, 1000.0))
            for skill in sorted(set(times) | set(unreached))
            for values in [times.get(skill, [])]]


def _task_c(trials: Sequence[TaskTrial]) -> TaskCTimes | None:
    mine = [t for t in trials if t.task.scene == TASK_C_SCENE]
    if not mine:
        return None
    seconds = [t.seconds if t.compiled else MISSED for t in mine]
    return TaskCTimes(mine[0].atomic_steps, [round(t.seconds, 3) for t in mine],
                      [t.compiled for t in mine], percentile(seconds, 50),
                      percentile(seconds, 100),
                      [f"seed {t.seed}: {t.failure}" for t in mine if t.failure])


def _target(target: float, measured: Percentile) -> dict[str, object]:
    met = None if measured is None else measured != "missed" and float(measured) <= target
    return {"target": target, "measured": measured, "met": met}


def summarise(trials: Sequence[TaskTrial], seeds: int, suites: list[str],
              model: RobotModel) -> CompileBenchResult:
    """The figures of `trials` (see the module docstring)."""
    steps = [s for t in trials for s in t.times if s[0] != PARK_SKILL]
    p50 = percentile([s for _, s in steps], 50, 1000.0)
    p99 = percentile([s for _, s in steps], 99, 1000.0)
    failures = Counter(normalised(t.failure) for t in trials if t.failure)
    causes = Counter(c for t in trials if t.failure for c in failure_causes(t.failure))
    task_c = _task_c(trials)
    compiled = [s for t in trials for s in t.steps if not s.parking]
    targets = {"p50_ms": _target(TARGET_P50_S * 1000, p50),
               "p99_ms": _target(TARGET_P99_S * 1000, p99),
               "task_c_s": _target(TARGET_TASK_C_S, None if task_c is None else task_c.max_s)}
    return CompileBenchResult(
        seeds, suites, _rates(trials, lambda t: t.task.suite),
        _rates(trials, lambda t: f"{t.task.suite}/{t.task.task}"),
        SuccessRate("all", len(trials), sum(t.compiled for t in trials)),
        _skill_times(trials), p50, p99, dict(failures.most_common()),
        dict(causes.most_common()), task_c, breakdown(model, compiled[:BREAKDOWN_STEPS]),
        round(sum(s.compiled.trajectory.duration for s in compiled), 3),
        round(sum(s.compiled.constant_velocity.duration for s in compiled), 3), targets)


def breakdown(model: RobotModel, steps: Sequence[CompiledStep]) -> dict[str, float]:
    """Mean time [ms] of each stage after arm choice, re-run on compiled plans."""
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


def _figure(value: Percentile, unit: str) -> str:
    """A percentile in `unit` ("missed"; "-": nothing attempted)."""
    if value is None or isinstance(value, str):
        return "-" if value is None else value
    return f"{value:.{1 if unit == 'ms' else 3}f} {unit}"


def summary_lines(result: CompileBenchResult) -> list[str]:
    """The text summary of `msf bench compile` (failure reasons whole, the commonest
    `SHOWN_FAILURES`)."""
    total = result.total
    lines = [f"{total.tried} tasks ({', '.join(result.suites)}; {result.seeds} seeded "
             f"layout(s) each): {total.compiled} compiled whole ({100 * total.rate:.1f} %)"]
    for row in result.per_suite:
        tasks = [t for t in result.per_task if t.name.startswith(f"{row.name}/")]
        lines.append(f"  {row.name}: {row.compiled}/{row.tried} ({100 * row.rate:.1f} %): "
                     + ", ".join(f"{t.name.split('/', 1)[1]} {t.compiled}/{t.tried}"
                                 for t in tasks))
    lines += [f"  {s.skill:<8} {s.attempted:>4} attempted  {s.compiled:>4} compiled  "
              f"{s.missed:>4} missed  {s.not_reached:>4} not reached  "
              f"p50 {_figure(s.p50_ms, 'ms')}  p99 {_figure(s.p99_ms, 'ms')}"
              for s in result.skills]
    lines.append(f"  all atomic steps: p50 {_figure(result.p50_ms, 'ms')}  "
                 f"p99 {_figure(result.p99_ms, 'ms')} (a failed step counts as a miss)")
    if (c := result.task_c) is not None:
        lines.append(f"  Task C ({c.atomic_steps} atomic steps): {sum(c.compiled)}/"
                     f"{len(c.compiled)} layouts compiled; p50 {_figure(c.p50_s, 's')}  "
                     f"max {_figure(c.max_s, 's')}")
        lines += [f"    {failure}" for failure in c.failures]
    lines.append("  failures (numbers as N):")
    lines += [f"    {n}x {why}" for why, n in list(result.failures.items())[:SHOWN_FAILURES]]
    if len(result.failures) > SHOWN_FAILURES:
        lines.append(f"    … {len(result.failures) - SHOWN_FAILURES} more "
                     "(--json lists them all)")
    lines.append("  why each arm gave up (its last try), or the failure's kind:")
    lines += [f"    {n}x {why}" for why, n in result.causes.items()]
    parts = ", ".join(f"{k} {v:.1f} ms" for k, v in result.breakdown_ms.items())
    lines.append(f"  where the time goes (per compiled step, after arm choice): {parts}")
    if result.toppra_duration_s > 0.0:
        ratio = result.constant_velocity_duration_s / result.toppra_duration_s
        lines.append(f"  trajectory time of the compiled steps: TOPPRA "
                     f"{result.toppra_duration_s:.1f} s, constant velocity "
                     f"{result.constant_velocity_duration_s:.1f} s ({ratio:.2f}x longer)")
    for name, target in result.targets.items():
        met = target["met"]
        verdict = "not run" if met is None else "met" if met else "MISSED"
        lines.append(f"  {name}: {target['measured']} (target {target['target']}): {verdict}")
    return lines
