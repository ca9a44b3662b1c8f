"""The worker pool: long-lived workers, a dead worker's trial recorded as a crash and a
hung one as a timeout, each with the last stage reached, and the run goes on."""

from pathlib import Path

from maniskill.eval.eval_trial import plan_trials
from maniskill.eval.suite_tasks import load_suite_tasks, load_suite_trials
from maniskill.eval.trial_result import TrialResult
from maniskill.eval.trial_runner import RunnerSetup
from maniskill.eval.worker_pool import WorkerPool
from tests.eval.faulty_runners import FaultyRunner


def test_a_dead_worker_is_a_crash_a_hung_trial_a_timeout_and_the_rest_still_run(
        tmp_path: Path) -> None:
    trials = plan_trials(load_suite_tasks(), load_suite_trials(), ["functional"], ["full"],
                         trials=2)
    results: list[TrialResult] = []
    pool = WorkerPool(RunnerSetup(tmp_path), 2, trial_timeout_s=1.5, factory=FaultyRunner)
    pool.run(trials, results.append)
    assert sorted(r.key for r in results) == sorted(t.key for t in trials)
    by_unit: dict[str, list[TrialResult]] = {}
    for r in results:
        by_unit.setdefault(r.unit, []).append(r)
    assert [(r.stage, r.step, r.skill) for r in by_unit["press"]] == [("crash", 0, "Press")] * 2
    assert by_unit["press"][0].evidence == (
        "the worker died (exit code 3) at stage ground of step 0 (Press)")
    assert [(r.stage, r.step) for r in by_unit["pour"]] == [("timeout", 1)] * 2
    assert by_unit["pour"][0].evidence == "past the 1.5 s limit at stage execute of step 1 (MoveTo)"
    assert by_unit["pour"][0].wall_s >= 1.5
    assert {r.stage for u in ("unscrew", "fold") for r in by_unit[u]} == {"compile"}
    assert pool.workers == []  # stopped on return
