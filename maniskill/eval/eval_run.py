"""One `msf eval`: the trials of the suites asked for, those the results folder lacks run in
worker processes (or as Ray tasks), each result committed as it ends.

Rerunning the same command skips what is done; the results folder must have been made by
the same code, library, artifacts, robot, scenes and seeds (`provenance`).
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.eval.eval_trial import METHODS, Trial, plan_trials
from maniskill.eval.provenance import provenance
from maniskill.eval.results_db import ResultsDatabase
from maniskill.eval.suite_tasks import load_suite_tasks, load_suite_trials, paper_suites_file
from maniskill.eval.trial_result import TrialResult
from maniskill.eval.trial_runner import RunnerSetup
from maniskill.eval.worker_pool import RunnerFactory, WorkerPool
from maniskill.exceptions import ManiskillError
from maniskill.library import SkillLibrary

#: A trial past this much wall time is recorded as `timeout` (a hang guard only) [s].
TRIAL_TIMEOUT_S = 600.0


class EvalStopped(ManiskillError):
    """The run was stopped after a given number of committed trials (`stop_after`: a test's
    deterministic interruption)."""


@dataclass(frozen=True)
class EvalRequest:
    """What `msf eval` was asked (see its --help); `ray` is None (local workers), "auto"
    or a cluster address."""

    out: Path
    suites: tuple[str, ...] = ("instance_transfer", "functional", "long_horizon")
    methods: tuple[str, ...] = tuple(METHODS)
    grounder: str = "oracle"
    noise: str = "none"
    trials: int | None = None
    first_seed: int = 0
    workers: int = 2
    ray: str | None = None
    artifacts: Path = Path("skills/filled")
    suites_file: Path | None = None
    trial_timeout_s: float = TRIAL_TIMEOUT_S


@dataclass(frozen=True)
class EvalProgress:
    """Where a run stands: trials planned, already done before it started, finished now,
    and successes among all finished."""

    planned: int
    skipped: int
    finished: int
    successes: int


ProgressSink = Callable[[EvalProgress, TrialResult | None], None]


def planned_trials(request: EvalRequest) -> tuple[Trial, ...]:
    """The trials `request` asks for (raises SuiteError for bad suites, methods, ...)."""
    path = request.suites_file or paper_suites_file()
    return plan_trials(load_suite_tasks(path), load_suite_trials(path), request.suites,
                       request.methods, request.grounder, request.noise, request.trials,
                       request.first_seed)


def shipped_library() -> SkillLibrary:
    """The skill library every trial runs (the shipped sources)."""
    from maniskill.dsl.library_compiler import default_sources
    from maniskill.dsl.loader import load_library

    return load_library(default_sources()).library


def request_provenance(request: EvalRequest, library: SkillLibrary) -> dict[str, str]:
    """What the results folder must have been made by (see `provenance`)."""
    from maniskill.artifacts.skill_library_document import schema_hash

    return provenance(request.artifacts, request.suites_file or paper_suites_file(),
                      schema_hash(library), request.first_seed)


def fill_planned(trials: Sequence[Trial], artifacts: Path, library: SkillLibrary) -> int:
    """Fills (offline agent, cached) every step of every distinct instruction and method of
    `trials` into `artifacts` before anything is hashed, so that the trials only read it
    and the results folder's provenance stays the same when the command is run again.
    Returns the artifacts filled now (0: all were there). An instruction the planner
    refuses is left to its trials (which stop at plan)."""
    from maniskill.exceptions import PlanError
    from maniskill.fill.offline_agent import OfflineAgent
    from maniskill.fill.program_filler import fill_program
    from maniskill.plan.planner import Planner

    planner, agent = Planner(library), OfflineAgent()
    filled = 0
    for instruction, method in dict.fromkeys((t.instruction, t.method) for t in trials):
        try:
            program = planner.plan(instruction)
        except PlanError:
            continue
        ablation = "a2" if method == "a2" else "none"  # a1 runs the method's artifacts
        filled += sum(r.cache == "miss" for r in fill_program(program, library, agent,
                                                              artifacts, ablation))
    return filled


def run_eval(request: EvalRequest, on_progress: ProgressSink | None = None,
             stop_after: int | None = None, factory: RunnerFactory | None = None
             ) -> list[TrialResult]:
    """Runs what the results folder lacks of `request` and returns every planned trial's
    result, in plan order.

    Raises:
        SuiteError: an unknown suite, method, grounder or noise, or a bad trial count.
        ResultsFolderError: the folder is not ours or was made by something else.
        RayUnavailable: `--ray` given without the ray package, or no cluster there.
        EvalStopped: `stop_after` trials were committed (what was committed stays).
    """
    trials = planned_trials(request)
    if request.ray is not None:
        from maniskill.eval.ray_pool import probe_cluster

        probe_cluster(request.ray)  # an unreachable cluster: refused before the folder is made
    library = shipped_library()
    fill_planned(trials, request.artifacts, library)
    database = ResultsDatabase.open(request.out, request_provenance(request, library))
    try:
        done = database.done()
        todo = [t for t in trials if t.key not in done]
        planned = {t.key for t in trials}
        earlier = [r for r in database.results() if r.key in planned]
        state = {"finished": len(earlier), "successes": sum(r.succeeded for r in earlier),
                 "added": 0}
        skipped = len(earlier)

        def report(result: TrialResult | None) -> None:
            if on_progress is not None:
                on_progress(EvalProgress(len(trials), skipped, state["finished"],
                                         state["successes"]), result)

        def store(result: TrialResult) -> None:
            database.add(result)
            state["finished"] += 1
            state["successes"] += int(result.succeeded)
            state["added"] += 1
            report(result)
            if stop_after is not None and state["added"] >= stop_after:
                raise EvalStopped(f"stopped after {state['added']} trials, as asked")

        report(None)
        if todo:
            setup = RunnerSetup(request.artifacts.resolve())
            _pool(request, setup, factory).run(todo, store)
        by_key = {r.key: r for r in database.results()}
        return [by_key[t.key] for t in trials]
    finally:
        database.close()


def _pool(request: EvalRequest, setup: RunnerSetup, factory: RunnerFactory | None) -> Any:
    if request.ray is not None:
        from maniskill.eval.ray_pool import RayPool

        return RayPool(setup, request.ray, request.trial_timeout_s)
    if factory is not None:
        return WorkerPool(setup, request.workers, request.trial_timeout_s, factory)
    return WorkerPool(setup, request.workers, request.trial_timeout_s)


def summary(results: Sequence[TrialResult]) -> dict[str, Any]:
    """`--json`: per suite, unit and method, trials, successes and the success rate."""
    out: dict[str, Any] = {}
    for r in results:
        cell = out.setdefault(r.suite, {}).setdefault(r.unit, {}).setdefault(
            r.method, {"trials": 0, "successes": 0})
        cell["trials"] += 1
        cell["successes"] += int(r.succeeded)
    for units in out.values():
        for methods in units.values():
            for cell in methods.values():
                cell["success_rate"] = round(cell["successes"] / cell["trials"], 4)
    return out
