"""The report's figures: valid PNG files of a readable size, written atomically."""

import struct
from pathlib import Path

import pytest

from maniskill.eval.eval_plots import plot_success_by_unit, plot_task_c_survival
from maniskill.eval.eval_report import EvalReport, ReportError, build_report
from maniskill.eval.paper_results import load_paper_results
from tests.eval.test_eval_report import TASK_C_CALLS, result, small_case

_PNG = b"\x89PNG\r\n\x1a\n"


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == _PNG and data[12:16] == b"IHDR" and data.endswith(b"IEND\xaeB`\x82")
    width, height = struct.unpack(">II", data[16:24])
    return width, height


@pytest.fixture(scope="module")
def report() -> EvalReport:
    results = [
        *small_case(),
        result("pour", 0, "a1", succeeded=False, stage="ground", steps_completed=0),
        result("task_c", 0, "full", step_calls=TASK_C_CALLS),
        result("task_c", 1, "full", succeeded=False, stage="execute", step_calls=TASK_C_CALLS,
               steps_completed=14),
        result("task_c", 0, "a1", succeeded=False, stage="execute", step_calls=TASK_C_CALLS,
               steps_completed=5),
    ]
    return build_report(results, load_paper_results())


def test_success_by_unit_is_a_png(report: EvalReport, tmp_path: Path) -> None:
    path = tmp_path / "plots" / "success.png"
    plot_success_by_unit(report, path)
    width, height = _png_size(path)
    assert 1000 <= width <= 4000 and 400 <= height <= 1000
    assert path.stat().st_size > 20_000
    assert [p.name for p in path.parent.iterdir()] == ["success.png"]  # no temporary left


def test_task_c_survival_is_a_png(report: EvalReport, tmp_path: Path) -> None:
    path = tmp_path / "survival.png"
    plot_task_c_survival(report, path)
    width, height = _png_size(path)
    assert (width, height) == (1440, 600)
    assert path.stat().st_size > 20_000


def test_without_paper_results_the_figures_still_draw(tmp_path: Path) -> None:
    report = build_report([*small_case(), result("task_c", step_calls=TASK_C_CALLS)], None)
    plot_success_by_unit(report, tmp_path / "success.png")
    plot_task_c_survival(report, tmp_path / "survival.png")
    assert _png_size(tmp_path / "survival.png") == (1440, 600)


def test_no_task_c_trials_no_survival_figure(tmp_path: Path) -> None:
    report = build_report(small_case(), None)
    with pytest.raises(ReportError) as caught:
        plot_task_c_survival(report, tmp_path / "survival.png")
    assert str(caught.value) == ("no Task C trials (unit task_c) in the results: no survival "
                                 "to plot")
    assert not (tmp_path / "survival.png").exists()
