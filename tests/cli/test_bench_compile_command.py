"""`msf bench compile` through typer's CliRunner: the JSON document of one suite on one
seed, progress on stderr, the text summary with its misses and verdicts and failure
reasons whole, and an unknown suite refused (the compile times are measured, never
asserted)."""

import json

import pytest
from typer.testing import CliRunner

from maniskill.bench import compile_bench
from maniskill.bench.compile_bench import (
    CompileBenchResult,
    SkillTimes,
    SuccessRate,
    TaskCTimes,
)
from maniskill.cli.app import app

runner = CliRunner()
REASON = ("step 0 (Grasp) failed: no free arm can do it on red lego and the steps that keep "
          "that object; left: step 0 (Grasp): IK failed (not_converged) for the left arm at "
          "tcp (N, N, N) m in base_link: best residual N mm, N deg after N start(s) (seed N)")


def test_json_counts_one_suite_on_one_seed() -> None:
    result = runner.invoke(app, ["bench", "compile", "--seeds", "1", "--suite", "functional",
                                 "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert (data["seeds"], data["suites"]) == (1, ["functional"])
    # Unscrew compiles at seed 0 once the torso takes the posture chosen for it; so does
    # the pour, its rim pinched leaning toward the lip, and the fold, its arms side by side.
    assert [(r["name"], r["tried"], r["compiled"]) for r in data["per_task"]] == [
        ("functional/unscrew", 1, 1), ("functional/pour", 1, 1), ("functional/press", 1, 1),
        ("functional/fold", 1, 1)]
    assert data["total"] == {"name": "all", "tried": 4, "compiled": 4, "rate": 1.0}
    assert sum(data["failures"].values()) == 0
    assert data["task_c"] is None
    assert data["targets"]["task_c_s"] == {"target": 1.5, "measured": None, "met": None}
    assert data["targets"]["p50_ms"]["target"] == 30.0


def test_progress_goes_to_stderr() -> None:
    result = runner.invoke(app, ["bench", "compile", "--seeds", "1", "--suite", "functional"])
    assert result.exit_code == 0, result.output
    assert result.stderr.splitlines() == [
        "  functional_unscrew seed 0 (1/4) …", "  functional_pour seed 0 (2/4) …",
        "  functional_press seed 0 (3/4) …", "  functional_fold seed 0 (4/4) …"]
    lines = result.stdout.splitlines()
    assert lines[:2] == [
        "4 tasks (functional; 1 seeded layout(s) each): 4 compiled whole (100.0 %)",
        "  functional: 4/4 (100.0 %): unscrew 1/1, pour 1/1, press 1/1, fold 1/1"]


def test_text_shows_misses_verdicts_and_whole_reasons(monkeypatch: pytest.MonkeyPatch) -> None:
    def measured(*args: object, **kwargs: object) -> CompileBenchResult:
        return CompileBenchResult(
            1, ["long_horizon"], [SuccessRate("long_horizon", 1, 0)],
            [SuccessRate("long_horizon/task_c", 1, 0)], SuccessRate("all", 1, 0),
            [SkillTimes("Grasp", 1, 0, 1, 3, "missed", "missed"),
             SkillTimes("Rotate", 0, 0, 0, 1, None, None)],
            "missed", "missed", {REASON: 1}, {"IK failed (not_converged)": 1},
            TaskCTimes(19, [0.25], [False], "missed", "missed", [f"seed 0: {REASON}"]),
            {"joint_path_ik": 0.0, "timing_toppra": 0.0, "validation": 0.0}, 0.0, 0.0,
            {"p50_ms": {"target": 30.0, "measured": "missed", "met": False},
             "task_c_s": {"target": 1.5, "measured": "missed", "met": False}})

    monkeypatch.setattr(compile_bench, "run_compile_bench", measured)
    result = runner.invoke(app, ["bench", "compile", "--seeds", "1"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert len(REASON) > 200
    assert lines == [
        "1 tasks (long_horizon; 1 seeded layout(s) each): 0 compiled whole (0.0 %)",
        "  long_horizon: 0/1 (0.0 %): task_c 0/1",
        "  Grasp       1 attempted     0 compiled     1 missed     3 not reached  "
        "p50 missed  p99 missed",
        "  Rotate      0 attempted     0 compiled     0 missed     1 not reached  p50 -  p99 -",
        "  all atomic steps: p50 missed  p99 missed (a failed step counts as a miss)",
        "  Task C (19 atomic steps): 0/1 layouts compiled; p50 missed  max missed",
        f"    seed 0: {REASON}",
        "  failures (numbers as N):",
        f"    1x {REASON}",
        "  why each arm gave up (its last try), or the failure's kind:",
        "    1x IK failed (not_converged)",
        "  where the time goes (per compiled step, after arm choice): joint_path_ik 0.0 ms, "
        "timing_toppra 0.0 ms, validation 0.0 ms",
        "  p50_ms: missed (target 30.0): MISSED",
        "  task_c_s: missed (target 1.5): MISSED"]


def test_an_unknown_suite_is_refused() -> None:
    result = runner.invoke(app, ["bench", "compile", "--suite", "functonal"])
    assert result.exit_code == 1
    assert result.stderr == ("error: unknown suite 'functonal'; known: instance_transfer, "
                             "functional, long_horizon\n")
    assert result.stdout == ""
