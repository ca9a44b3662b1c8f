"""`msf bench compile`'s text summary gives failure reasons whole (the benchmark itself is
replaced: its timings are measured, never asserted)."""

import pytest
from typer.testing import CliRunner

from maniskill.bench import compile_bench
from maniskill.bench.compile_bench import CompileBenchResult, SkillTimes
from maniskill.cli.app import app

runner = CliRunner()
REASON = ("step 0 (Grasp) failed: no free arm can do it on red lego and the steps that keep "
          "that object; left: step 0 (Grasp): IK failed (not_converged) for the left arm at "
          "tcp (0.9000, 0.3000, 0.8000) m in base_link: best residual 120.00 mm, 3.00 deg "
          "after 8 start(s) (seed 0)")


def test_failure_reasons_are_not_cut(monkeypatch: pytest.MonkeyPatch) -> None:
    def measured(*args: object, **kwargs: object) -> CompileBenchResult:
        return CompileBenchResult(
            1, [SkillTimes("Grasp", 0, 1, None, None, REASON)], None, None, {}, None,
            "Task C: " + REASON, 0.0, 0.0)

    monkeypatch.setattr(compile_bench, "run_compile_bench", measured)
    result = runner.invoke(app, ["bench", "compile", "--trials", "1"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert len(REASON) > 200
    assert f"  Grasp       0 steps  no step compiled  1 failed, e.g. {REASON}" in lines
    assert f"  Task C failed: Task C: {REASON}" in lines
