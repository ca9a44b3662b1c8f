"""The report of hand-made trial results: exact table numbers and Markdown lines, "—" for
a unit a method has no trials of, failure attribution, costs, and Task C's survival."""

import csv
import io
import json

import pytest

from maniskill.eval.eval_report import (
    FAILURE_STAGES,
    MISSING,
    NO_TOKENS,
    TASK_C_STEP_CALLS,
    FailureCounts,
    ReportError,
    Spread,
    Tally,
    build_report,
    render_csv,
    render_markdown,
    report_json,
    survives,
)
from maniskill.eval.eval_trial import Trial
from maniskill.eval.paper_results import TASK_C_PAPER_STEPS, PaperResults, load_paper_results
from maniskill.eval.trial_result import TrialResult

#: Task C's plan: Pick, Place three times, the Pour's three atomic steps, Pick, Place.
TASK_C_CALLS = (0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 6, 7, 7, 8, 8)
_SUITE_OF = {"unscrew": "functional", "pour": "functional", "press": "functional",
             "fold": "functional", "six_objects": "long_horizon",
             "stack_cones": "long_horizon", "task_c": "long_horizon"}


def trial(unit: str = "bowl", index: int = 0, method: str = "full",
          grounder: str = "oracle") -> Trial:
    """A trial of `unit` (its suite from the unit's name)."""
    suite = _SUITE_OF.get(unit, "instance_transfer")
    return Trial(suite, unit, index, method, grounder, "none", index, unit, f"scene_{unit}",
                 f"do the {unit} task")


def result(unit: str = "bowl", index: int = 0, method: str = "full", *,
           succeeded: bool = True, stage: str = "done", believed: bool | None = None,
           step_calls: tuple[int, ...] = (0, 0, 1, 1), steps_completed: int | None = None,
           tokens: int = 0, simulated_s: float = 4.0, wall_s: float = 2.0,
           grounder: str = "oracle") -> TrialResult:
    """A finished trial (a run report's); `stopped` stages go through `TrialResult.stopped`."""
    of = trial(unit, index, method, grounder)
    if stage in ("plan", "fill", "timeout", "crash"):
        return TrialResult.stopped(of, stage, f"{stage} of {of.label}", wall_s=wall_s)
    done = len(step_calls) if steps_completed is None else steps_completed
    return TrialResult(
        of.suite, of.unit, of.index, of.method, of.grounder, of.noise, of.seed, of.task,
        of.scene, of.instruction, succeeded=succeeded,
        believed=stage == "done" if believed is None else believed, stage=stage,
        step=None if stage == "done" else done, skill=None if stage == "done" else "Grasp",
        evidence="" if stage == "done" else f"{stage} failed", steps_completed=done,
        step_calls=step_calls, calls_total=len(set(step_calls)), world=None, tokens=tokens,
        simulated_s=simulated_s, wall_s=wall_s)


def small_case() -> list[TrialResult]:
    """bowl: full 1 of 2, a1 1 of 1; pen: full 0 of 1 (execute), a1 no trials."""
    return [
        result("bowl", 0, "full"),
        result("bowl", 1, "full", succeeded=False, stage="post", steps_completed=3),
        result("bowl", 0, "a1"),
        result("pen", 0, "full", succeeded=False, stage="execute", steps_completed=1),
    ]


@pytest.fixture(scope="module")
def paper() -> PaperResults:
    return load_paper_results()


def test_success_table_numbers_and_the_average_over_the_rows(paper: PaperResults) -> None:
    report = build_report(small_case(), paper)
    assert report.methods == ("full", "a1") and report.trials == 4
    (table,) = report.suites
    assert [r.unit for r in table.rows] == ["pen", "bowl"]  # the paper's order of groups
    pen, bowl = table.rows
    assert pen.ours == {"full": Tally(0, 1)}
    assert pen.paper == {"full": Tally(15, 17), "a1": Tally(12, 17)}
    assert bowl.ours == {"full": Tally(1, 2), "a1": Tally(1, 1)}
    assert table.average["a1"] == Spread(1.0, 0.0, 1)
    full = table.average["full"]
    assert (full.mean, full.std, full.units) == pytest.approx((0.25, 0.5 / 2 ** 0.5, 2))
    spread = table.paper_average["full"]  # the sample standard deviation, as the paper's
    assert (spread.mean, spread.std, spread.units) == pytest.approx(
        (16 / 17, 2 ** 0.5 / 17, 2))


def test_markdown_of_the_small_case(paper: PaperResults) -> None:
    lines = render_markdown(build_report(small_case(), paper)).splitlines()
    start = lines.index("## Instance transfer: success per object group "
                        "(cf. the paper's Table II)")
    assert lines[start + 2:start + 9] == [
        "| group | full | a1 | paper full (real robot) | paper a1 (real robot) |",
        "| :--- | ---: | ---: | ---: | ---: |",
        "| pen | 0/1 (0.0%) | — | 15/17 (88.2%) | 12/17 (70.6%) |",
        "| bowl | 1/2 (50.0%) | 1/1 (100.0%) | 17/17 (100.0%) | 15/17 (88.2%) |",
        "| Average | 25.0% | 100.0% | 94.1% | 79.4% |",
        "| Std (percentage points) | 35.4 | 0.0 | 8.3 | 12.5 |",
        "",
    ]
    assert lines[2] == ("4 trials in simulation (grounder oracle, depth noise none); "
                        "methods: full, a1.")


def test_without_paper_results_there_are_no_paper_columns() -> None:
    text = render_markdown(build_report(small_case(), None))
    assert "real robot" not in text
    assert "| pen | 0/1 (0.0%) | — |" in text.splitlines()


def test_a_method_without_trials_of_a_unit_shows_a_dash_not_zero(paper: PaperResults) -> None:
    report = build_report(small_case(), paper)
    assert "a1" not in report.suites[0].rows[0].ours
    assert report_json(report)["suites"][0]["rows"][0]["ours"]["a1"] is None
    assert MISSING == "—"


def test_long_horizon_counts_and_mean_calls(paper: PaperResults) -> None:
    results = [
        result("task_c", 0, "full", step_calls=TASK_C_CALLS),
        result("task_c", 1, "full", succeeded=False, stage="execute", step_calls=TASK_C_CALLS,
               steps_completed=14),
        result("stack_cones", 0, "a2", succeeded=False, stage="ground",
               step_calls=(0, 0, 0, 1, 1, 1), steps_completed=0),
    ]
    lines = render_markdown(build_report(results, paper)).splitlines()
    start = lines.index("## Long-horizon tasks: successes per task (cf. the paper's Table IV)")
    assert lines[start + 2:start + 6] == [
        "| task | full | a2 | full mean calls completed | a2 mean calls completed "
        "| paper full (real robot) | paper a2 (real robot) |",
        "| :--- | ---: | ---: | ---: | ---: | ---: | ---: |",
        "| stack_cones | — | 0/1 | — | 0.0 | 8/10 | 8/10 |",
        "| task_c | 1/2 | — | 7.5 | — | 5/10 | 1/10 |",
    ]


@pytest.mark.parametrize(("steps_completed", "surviving"), [
    (14, (True,) * 8 + (False,) * 3),   # inside the Pour: its 1st and 2nd atomic steps done
    (12, (True,) * 6 + (False,) * 5),   # calls 0-5 done, the Pour not begun
    (11, (True,) * 5 + (False,) * 6),   # call 5's second step not done
    (15, (True,) * 9 + (False,) * 2),   # the Pour done
    (19, (True,) * 11),
    (0, (False,) * 11),
])
def test_task_c_survival_maps_paper_steps_to_calls_and_the_pours_atomic_steps(
        steps_completed: int, surviving: tuple[bool, ...]) -> None:
    trial_c = result("task_c", step_calls=TASK_C_CALLS, steps_completed=steps_completed,
                     succeeded=steps_completed == 19, stage="done" if steps_completed == 19
                     else "execute")
    assert tuple(survives(trial_c, s) for s in range(1, 12)) == surviving


def test_the_mapping_has_the_papers_eleven_steps() -> None:
    assert len(TASK_C_STEP_CALLS) == TASK_C_PAPER_STEPS
    assert [c for c, _ in TASK_C_STEP_CALLS] == [0, 1, 2, 3, 4, 5, 6, 6, 6, 7, 8]


def test_a_trial_stopped_before_running_survives_no_step() -> None:
    stopped = result("task_c", stage="timeout")
    assert not any(survives(stopped, s) for s in range(1, 12))


def test_survival_counts_and_markdown(paper: PaperResults) -> None:
    results = [result("task_c", k, "full", step_calls=TASK_C_CALLS, steps_completed=done,
                      succeeded=done == 19, stage="done" if done == 19 else "execute")
               for k, done in enumerate((19, 14, 3))]
    survival = build_report(results, paper).survival
    assert survival is not None
    assert survival.ours == {"full": (3, 2, 2, 2, 2, 2, 2, 2, 1, 1, 1)}
    assert survival.ours_trials == {"full": 3} and survival.paper_trials == 10
    assert survival.paper == {"full": (10, 10, 10, 9, 8, 8, 6, 6, 6, 5, 5)}
    lines = render_markdown(build_report(results, paper)).splitlines()
    start = lines.index("## Task C: trials still going after each of the paper's steps "
                        "(cf. its survival figure)")
    assert lines[start + 2:start + 4] == ["| paper step | our step | full | paper full "
                                          "(real robot) |", "| :--- | ---: | ---: | ---: |"]
    assert lines[start + 4] == "| 1 Pick | call 0 | 3/3 | 10/10 |"
    assert lines[start + 12] == "| 9 Rotate | call 6, 3rd atomic step | 1/3 | 6/10 |"
    assert lines[start + 14] == "| 11 Place | call 8 | 1/3 | 5/10 |"


def test_no_task_c_trials_no_survival(paper: PaperResults) -> None:
    report = build_report(small_case(), paper)
    assert report.survival is None and report_json(report)["task_c_survival"] is None
    assert "Task C" not in render_markdown(report)


def test_failure_attribution_by_stage_and_believed_but_failed(paper: PaperResults) -> None:
    results = [
        result("bowl", 0), result("bowl", 1, succeeded=False, stage="execute"),
        result("bowl", 2, succeeded=False, stage="ground"),
        result("pen", 0, succeeded=False, stage="timeout"),
        result("pen", 1, succeeded=False, stage="done"),  # believed done, the world says no
        result("pen", 2, succeeded=False, stage="execute"),
        result("pour", 0, "a2", succeeded=False, stage="crash"),
        result("press", 0, "a2", stage="post"),  # the run stopped, the world says done
    ]
    report = build_report(results, paper)
    zero = dict.fromkeys(FAILURE_STAGES, 0)
    assert report.failures == (
        FailureCounts("instance_transfer", "full", 6, 5,
                      {**zero, "execute": 2, "ground": 1, "timeout": 1}, 1, 0),
        FailureCounts("functional", "a2", 2, 1, {**zero, "crash": 1}, 0, 1),
    )
    lines = render_markdown(report).splitlines()
    assert ("| suite | method | trials | failed | plan | fill | ground | pre | compile | "
            "validate | execute | post | timeout | crash | believed done, world says no | "
            "run failed, world says done |") in lines
    assert ("| instance_transfer | full | 6 | 5 | 0 | 0 | 1 | 0 | 0 | 0 | 2 | 0 | 1 | 0 | 1 "
            "| 0 |") in lines
    assert "| functional | a2 | 2 | 1 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 1 | 0 | 1 |" in lines


def test_costs_tokens_and_trials_per_minute(paper: PaperResults) -> None:
    results = [result("bowl", 0, wall_s=20.0, simulated_s=5.5),
               result("bowl", 1, wall_s=10.0, simulated_s=4.25),
               result("bowl", 0, "a2", tokens=1234, wall_s=0.0)]
    report = build_report(results, paper)
    full, a2 = report.costs
    assert (full.trials, full.tokens, full.wall_s, full.simulated_s) == (2, 0, 30.0, 9.75)
    assert full.trials_per_minute == 4.0 and a2.trials_per_minute is None
    lines = render_markdown(report).splitlines()
    assert f"| full | 2 | {NO_TOKENS} | 30.0 | 9.8 | 4.0 |" in lines
    assert "| a2 | 1 | 1,234 | 0.0 | 4.0 | — |" in lines


def test_csv_is_one_long_table(paper: PaperResults) -> None:
    text = render_csv(build_report(small_case(), paper))
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["block", "suite", "unit", "method", "source", "measure", "value",
                       "trials", "rate"]
    assert rows[1:6] == [
        ["success", "instance_transfer", "pen", "full", "ours", "successes", "0", "1", "0.0"],
        ["success", "instance_transfer", "pen", "full", "paper", "successes", "15", "17",
         "0.8824"],
        ["success", "instance_transfer", "pen", "a1", "paper", "successes", "12", "17",
         "0.7059"],
        ["success", "instance_transfer", "bowl", "full", "ours", "successes", "1", "2", "0.5"],
        ["success", "instance_transfer", "bowl", "a1", "ours", "successes", "1", "1", "1.0"],
    ]
    assert ["average", "instance_transfer", "", "full", "ours", "std_rate", "0.3536", "2",
            ""] in rows
    assert ["failure", "instance_transfer", "", "full", "ours", "post", "1", "3", ""] in rows
    assert ["cost", "", "", "a1", "ours", "trials_per_minute", "30.0", "1", ""] in rows
    assert all(len(r) == 9 for r in rows)


def test_json_is_serialisable_and_keeps_ours_and_the_papers_apart(paper: PaperResults) -> None:
    data = report_json(build_report(small_case(), paper))
    assert json.loads(json.dumps(data)) == data
    bowl = data["suites"][0]["rows"][1]
    assert bowl["ours"]["full"] == {"successes": 1, "trials": 2, "rate": 0.5}
    assert bowl["paper_real_robot"]["full"] == {"successes": 17, "trials": 17, "rate": 1.0}
    assert data["suites"][0]["average"]["ours"]["a1"] == {"mean_rate": 1.0, "std_rate": 0.0,
                                                          "units": 1}
    assert data["costs"][0] == {"method": "full", "trials": 3, "tokens": 0, "wall_s": 6.0,
                                "simulated_s": 12.0, "trials_per_minute": 30.0}


def test_no_results_a_trial_twice_or_mixed_runs_are_refused(paper: PaperResults) -> None:
    with pytest.raises(ReportError) as caught:
        build_report([], paper)
    assert str(caught.value) == "no trial results to report; run msf eval into the folder first"
    with pytest.raises(ReportError) as caught:
        build_report([result("bowl"), result("bowl")], paper)
    assert str(caught.value) == ("trial ('instance_transfer', 'bowl', 0, 'full', 'oracle', "
                                 "'none') appears twice in the results")
    with pytest.raises(ReportError) as caught:
        build_report([result("bowl"), result("bowl", grounder="learned")], paper)
    assert str(caught.value) == ("results of several runs mixed (grounder learned noise none: "
                                 "1 trials, grounder oracle noise none: 1 trials); report "
                                 "each apart")
