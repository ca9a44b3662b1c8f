"""The report of an evaluation: its trials' results as the paper's tables, beside the
paper's own real-robot numbers (in columns of their own, never merged with ours).

Blocks: success per unit and method for each suite (Table II: object groups, with their
average and standard deviation; Table III: functional tasks; Table IV: long-horizon counts,
with the mean calls completed), where failed trials stopped, what each method cost, and
Task C's survival after each of the paper's steps (see `survives` for how its steps map to
our calls). A unit a method has no trials of shows "—", never 0.

Renderers: `render_markdown` (the paper's layout), `render_csv` (one long table, see there)
and `report_json`.
"""

import csv
import io
import statistics
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import Any

from maniskill.eval.eval_trial import METHODS
from maniskill.eval.paper_results import PaperResults
from maniskill.eval.trial_result import TRIAL_STAGES, TrialResult
from maniskill.exceptions import ManiskillError

#: Where a failed trial can have stopped; one that reached `done` was believed done by the
#: run and is counted apart (`believed_but_failed`).
FAILURE_STAGES = tuple(s for s in TRIAL_STAGES if s != "done")
INSTANCE_TRANSFER, LONG_HORIZON, TASK_C = "instance_transfer", "long_horizon", "task_c"
#: Task C: paper step s+1 is (our call, its atomic step; None: the whole call); see `survives`.
TASK_C_STEP_CALLS: tuple[tuple[int, int | None], ...] = (
    (0, None), (1, None), (2, None), (3, None), (4, None), (5, None),
    (6, 0), (6, 1), (6, 2), (7, None), (8, None),
)
#: Shown where a method has no trials of a unit (absent, not zero).
MISSING = "—"
#: Said of a method that spent no tokens: its artifacts came from the cache, not an agent.
NO_TOKENS = "0 (offline agent: no tokens)"
_TITLES = {
    INSTANCE_TRANSFER: ("Instance transfer: success per object group", "group", "Table II"),
    "functional": ("Functional tasks: success per task", "task", "Table III"),
    LONG_HORIZON: ("Long-horizon tasks: successes per task", "task", "Table IV"),
}
_ORDINALS = ("1st", "2nd", "3rd")


class ReportError(ManiskillError):
    """Results that cannot be reported (none, or several runs' trials mixed)."""


@dataclass(frozen=True)
class Tally:
    """`successes` of `trials` trials."""

    successes: int
    trials: int

    @property
    def rate(self) -> float:
        """The success rate (trials is never 0: an empty cell has no tally)."""
        return self.successes / self.trials


@dataclass(frozen=True)
class Spread:
    """The mean and population standard deviation of `units` per-unit success rates."""

    mean: float
    std: float
    units: int


@dataclass(frozen=True)
class UnitRow:
    """One unit's row: our tallies and the paper's, by method (a method without trials of
    it is absent), and, for long-horizon tasks, our mean calls completed per trial."""

    unit: str
    ours: Mapping[str, Tally]
    paper: Mapping[str, Tally]
    mean_calls: Mapping[str, float]


@dataclass(frozen=True)
class SuiteTable:
    """One suite's table; `average` and `paper_average` (by method, over the rows that
    method has) only for instance transfer, as the paper's Table II."""

    suite: str
    rows: tuple[UnitRow, ...]
    average: Mapping[str, Spread]
    paper_average: Mapping[str, Spread]


@dataclass(frozen=True)
class FailureCounts:
    """Where one method's failed trials of one suite stopped: `stages` has every one of
    `FAILURE_STAGES`; `believed_but_failed` the run believed done and the world says no;
    `failed_but_done` (counted among the successes, not here) the run stopped at a stage
    while the world says the task was done."""

    suite: str
    method: str
    trials: int
    failed: int
    stages: Mapping[str, int]
    believed_but_failed: int
    failed_but_done: int


@dataclass(frozen=True)
class MethodCost:
    """What one method's trials cost in all: tokens, and wall and simulated seconds."""

    method: str
    trials: int
    tokens: int
    wall_s: float
    simulated_s: float

    @property
    def trials_per_minute(self) -> float | None:
        """Trials per minute of summed trial wall time (one worker's pace; parallel workers
        finish more per elapsed minute); None when no wall time was recorded."""
        return self.trials / (self.wall_s / 60.0) if self.wall_s > 0 else None


@dataclass(frozen=True)
class TaskCSurvival:
    """Task C trials still going after each paper step: ours by method (of `ours_trials`
    trials) and the paper's real-robot counts (of `paper_trials`); `steps` the paper's
    step names ("" without paper results)."""

    steps: tuple[str, ...]
    ours: Mapping[str, tuple[int, ...]]
    ours_trials: Mapping[str, int]
    paper: Mapping[str, tuple[int, ...]]
    paper_trials: int


@dataclass(frozen=True)
class EvalReport:
    """Every block of the report (see the module docstring); `methods` are ours that have
    trials, in `METHODS` order, and the paper's columns are shown for these only."""

    trials: int
    grounder: str
    noise: str
    methods: tuple[str, ...]
    suites: tuple[SuiteTable, ...]
    failures: tuple[FailureCounts, ...]
    costs: tuple[MethodCost, ...]
    survival: TaskCSurvival | None
    has_paper: bool


def survives(result: TrialResult, paper_step: int) -> bool:
    """Whether a Task C trial was still going after the paper's step `paper_step` (1-11).

    The paper's 11 steps map to our 9 calls (Pick, Place three times, Pour, Pick, Place):

    - paper steps 1-6 are our calls 0-5;
    - paper steps 7-9 are the Pour's (call 6's) 1st, 2nd and 3rd atomic step (Grasp,
      MoveTo, Rotate);
    - paper steps 10-11 are our calls 7-8.

    A whole call j survives when it completed (`calls_completed > j`); atomic step k of
    call 6 when it is within `steps_completed` (the k-th position i with
    `step_calls[i] == 6` is below it). A call 6 with fewer atomic steps counts a missing one
    as the whole call.
    """
    call, atomic = TASK_C_STEP_CALLS[paper_step - 1]
    positions = [i for i, c in enumerate(result.step_calls) if c == call]
    if atomic is None or atomic >= len(positions):
        return result.calls_completed > call
    return positions[atomic] < result.steps_completed


def build_report(results: Iterable[TrialResult], paper: PaperResults | None) -> EvalReport:
    """The report of `results` (any order), with the paper's real-robot columns when
    `paper` is given.

    Raises:
        ReportError: no results, a trial twice, results of several grounders or noise
            models (each with its trial count), or paper survival steps that are not the
            paper's 11.
    """
    ordered = sorted(results, key=lambda r: r.key)
    if not ordered:
        raise ReportError("no trial results to report; run msf eval into the folder first")
    for earlier, later in pairwise(ordered):
        if earlier.key == later.key:
            raise ReportError(f"trial {later.key} appears twice in the results")
    conditions = Counter((r.grounder, r.noise) for r in ordered)
    if len(conditions) > 1:
        mixed = ", ".join(f"grounder {g} noise {n}: {k} trials"
                          for (g, n), k in sorted(conditions.items()))
        raise ReportError(f"results of several runs mixed ({mixed}); report each apart")
    if paper is not None and paper.survival_steps and (
            len(paper.survival_steps) != len(TASK_C_STEP_CALLS)):
        raise ReportError(f"the paper's Task C survival has {len(paper.survival_steps)} "
                          f"steps; its figure has {len(TASK_C_STEP_CALLS)}")
    present = {r.method for r in ordered}
    methods = (*(m for m in METHODS if m in present), *sorted(present - set(METHODS)))
    suite_order = [*(paper.trials if paper else ()), *sorted({r.suite for r in ordered})]
    suites = [s for s in dict.fromkeys(suite_order) if any(r.suite == s for r in ordered)]
    grounder, noise = next(iter(conditions))
    return EvalReport(
        trials=len(ordered), grounder=grounder, noise=noise, methods=methods,
        suites=tuple(_suite_table(s, [r for r in ordered if r.suite == s], methods, paper)
                     for s in suites),
        failures=tuple(_failures(s, m, [r for r in ordered if (r.suite, r.method) == (s, m)])
                       for s in suites for m in methods
                       if any((r.suite, r.method) == (s, m) for r in ordered)),
        costs=tuple(_cost(m, [r for r in ordered if r.method == m]) for m in methods),
        survival=_survival([r for r in ordered if r.unit == TASK_C], methods, paper),
        has_paper=paper is not None,
    )


def _suite_table(suite: str, results: Sequence[TrialResult], methods: Sequence[str],
                 paper: PaperResults | None) -> SuiteTable:
    ours = [r.unit for r in results]
    known = list(paper.counts.get(suite, {})) if paper else []
    units = [u for u in dict.fromkeys([*known, *ours]) if u in ours]
    rows = []
    for unit in units:
        cell: dict[str, Tally] = {}
        calls: dict[str, float] = {}
        theirs: dict[str, Tally] = {}
        for method in methods:
            mine = [r for r in results if (r.unit, r.method) == (unit, method)]
            if mine:
                cell[method] = Tally(sum(r.succeeded for r in mine), len(mine))
                if suite == LONG_HORIZON:
                    calls[method] = sum(r.calls_completed for r in mine) / len(mine)
            count = paper.count(suite, unit, method) if paper else None
            if paper is not None and count is not None and suite in paper.trials:
                theirs[method] = Tally(count, paper.trials[suite])
        rows.append(UnitRow(unit, cell, theirs, calls))
    if suite != INSTANCE_TRANSFER:
        return SuiteTable(suite, tuple(rows), {}, {})
    return SuiteTable(suite, tuple(rows), _spreads([r.ours for r in rows], methods),
                      _spreads([r.paper for r in rows], methods))


def _spreads(cells: Sequence[Mapping[str, Tally]], methods: Sequence[str]) -> dict[str, Spread]:
    out: dict[str, Spread] = {}
    for method in methods:
        rates = [c[method].rate for c in cells if method in c]
        if rates:
            # The sample standard deviation, as the paper's Table II reports it (9.13 for
            # its method's eight groups).
            std = statistics.stdev(rates) if len(rates) > 1 else 0.0
            out[method] = Spread(statistics.fmean(rates), std, len(rates))
    return out


def _failures(suite: str, method: str, results: Sequence[TrialResult]) -> FailureCounts:
    failed = [r for r in results if not r.succeeded]
    stages = Counter(r.stage for r in failed)
    return FailureCounts(suite, method, len(results), len(failed),
                         {s: stages[s] for s in FAILURE_STAGES},
                         sum(r.believed_but_failed for r in failed),
                         sum(r.succeeded and not r.believed for r in results))


def _cost(method: str, results: Sequence[TrialResult]) -> MethodCost:
    return MethodCost(method, len(results), sum(r.tokens for r in results),
                      round(sum(r.wall_s for r in results), 3),
                      round(sum(r.simulated_s for r in results), 3))


def _survival(results: Sequence[TrialResult], methods: Sequence[str],
              paper: PaperResults | None) -> TaskCSurvival | None:
    if not results:
        return None
    steps = range(1, len(TASK_C_STEP_CALLS) + 1)
    ours: dict[str, tuple[int, ...]] = {}
    counts: dict[str, int] = {}
    for method in methods:
        mine = [r for r in results if r.method == method]
        if mine:
            ours[method] = tuple(sum(survives(r, s) for r in mine) for s in steps)
            counts[method] = len(mine)
    names = paper.survival_steps if paper and paper.survival_steps else ("",) * len(steps)
    theirs = {m: paper.survival[m] for m in methods if paper and m in paper.survival}
    trials = paper.trials.get(LONG_HORIZON, 0) if paper else 0
    return TaskCSurvival(tuple(names), ours, counts, theirs, trials)


# --- Markdown ------------------------------------------------------------------------------


def _pct(rate: float) -> str:
    return f"{100 * rate:.1f}%"


def _tally(tally: Tally | None, counts_only: bool = False) -> str:
    if tally is None:
        return MISSING
    text = f"{tally.successes}/{tally.trials}"
    return text if counts_only else f"{text} ({_pct(tally.rate)})"


def _spread(spread: Spread | None, std: bool) -> str:
    if spread is None:
        return MISSING
    return f"{100 * spread.std:.1f}" if std else _pct(spread.mean)


def _paper_header(method: str) -> str:
    return f"paper {method} (real robot)"


def _table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |",
             "| " + " | ".join([":---", *["---:"] * (len(header) - 1)]) + " |"]
    lines.extend("| " + " | ".join(row) + " |" for row in rows)
    return lines


def _step_label(index: int, names: Sequence[str]) -> tuple[str, str]:
    call, atomic = TASK_C_STEP_CALLS[index]
    ours = f"call {call}" if atomic is None else f"call {call}, {_ORDINALS[atomic]} atomic step"
    return f"{index + 1} {names[index]}".strip(), ours


def _suite_lines(table: SuiteTable, report: EvalReport) -> list[str]:
    title, kind, paper_table = _TITLES.get(table.suite, (f"{table.suite}: success per unit",
                                                          "unit", ""))
    counts_only = table.suite == LONG_HORIZON
    methods = report.methods
    header = [kind, *methods]
    if counts_only:
        header += [f"{m} mean calls completed" for m in methods]
    if report.has_paper:
        header += [_paper_header(m) for m in methods]
    rows = []
    for row in table.rows:
        cells = [row.unit, *(_tally(row.ours.get(m), counts_only) for m in methods)]
        if counts_only:
            cells += [f"{row.mean_calls[m]:.1f}" if m in row.mean_calls else MISSING
                      for m in methods]
        if report.has_paper:
            cells += [_tally(row.paper.get(m), counts_only) for m in methods]
        rows.append(cells)
    if table.suite == INSTANCE_TRANSFER:
        for label, std in (("Average", False), ("Std (percentage points)", True)):
            cells = [label, *(_spread(table.average.get(m), std) for m in methods)]
            if report.has_paper:
                cells += [_spread(table.paper_average.get(m), std) for m in methods]
            rows.append(cells)
    heading = f"## {title}" + (f" (cf. the paper's {paper_table})" if paper_table else "")
    return [heading, "", *_table(header, rows), ""]


def _failure_lines(report: EvalReport) -> list[str]:
    header = ["suite", "method", "trials", "failed", *FAILURE_STAGES,
              "believed done, world says no", "run failed, world says done"]
    rows = [[f.suite, f.method, str(f.trials), str(f.failed),
             *(str(f.stages[s]) for s in FAILURE_STAGES), str(f.believed_but_failed),
             str(f.failed_but_done)]
            for f in report.failures]
    return ["## Failure attribution: where each failed trial stopped", "",
            "A failed trial the run believed done stopped at no stage: it is counted under "
            "\"believed done, world says no\". A trial the world judges done counts as a "
            "success even where the run stopped at a stage of its own; the last column "
            "counts those (not among the failed).", "", *_table(header, rows), ""]


def _cost_lines(report: EvalReport) -> list[str]:
    header = ["method", "trials", "tokens", "wall time (s)", "simulated time (s)",
              "trials per minute (wall)"]
    rows = [[c.method, str(c.trials), f"{c.tokens:,}" if c.tokens else NO_TOKENS,
             f"{c.wall_s:.1f}", f"{c.simulated_s:.1f}",
             MISSING if c.trials_per_minute is None else f"{c.trials_per_minute:.1f}"]
            for c in report.costs]
    return ["## Cost per method", "",
            "Wall time is the sum of the trials' own; parallel workers finish more trials per "
            "elapsed minute.", "", *_table(header, rows), ""]


def _survival_lines(report: EvalReport, survival: TaskCSurvival) -> list[str]:
    methods = report.methods
    header = ["paper step", "our step", *methods]
    if report.has_paper:
        header += [_paper_header(m) for m in methods]
    rows = []
    for i in range(len(TASK_C_STEP_CALLS)):
        cells = [*_step_label(i, survival.steps),
                 *(f"{survival.ours[m][i]}/{survival.ours_trials[m]}" if m in survival.ours
                   else MISSING for m in methods)]
        if report.has_paper:
            cells += [f"{survival.paper[m][i]}/{survival.paper_trials}" if m in survival.paper
                      else MISSING for m in methods]
        rows.append(cells)
    return ["## Task C: trials still going after each of the paper's steps "
            "(cf. its survival figure)", "", *_table(header, rows), ""]


def render_markdown(report: EvalReport) -> str:
    """The report as Markdown tables in the paper's layout (see the module docstring)."""
    lines = ["# Evaluation report", "",
             f"{report.trials} trials in simulation (grounder {report.grounder}, depth noise "
             f"{report.noise}); methods: {', '.join(report.methods)}."]
    if report.has_paper:
        lines.append("Columns \"paper … (real robot)\" are the paper's own results on the real "
                     "robot, shown beside ours and never merged with them.")
    lines.append("")
    for table in report.suites:
        lines += _suite_lines(table, report)
    lines += _failure_lines(report) + _cost_lines(report)
    if report.survival is not None:
        lines += _survival_lines(report, report.survival)
    return "\n".join(lines).rstrip("\n") + "\n"


# --- CSV -----------------------------------------------------------------------------------

#: The columns of `render_csv`'s long table.
CSV_COLUMNS = ("block", "suite", "unit", "method", "source", "measure", "value", "trials",
               "rate")


def _num(value: float | int | None) -> str:
    if value is None:
        return ""
    return str(value) if isinstance(value, int) else str(round(value, 4))


def render_csv(report: EvalReport) -> str:
    """The report as one long CSV table (`CSV_COLUMNS`), one measured value a row, so that
    every block reads into one data frame; `source` is `ours` or `paper` (the paper's real
    robot, never summed with ours). Blocks and their measures:

    - `success`: `successes` of `trials` per suite, unit and method, with `rate`;
    - `average` (instance transfer): `mean_rate` and `std_rate` over the units (in `trials`);
    - `calls` (long horizon): `mean_calls_completed` per trial;
    - `failure`: `failed`, each stage and `believed_but_failed`, of the trials;
    - `cost`: `tokens`, `wall_s`, `simulated_s`, `trials_per_minute` ("" unknown);
    - `survival`: Task C trials surviving paper step n (`step_<n>_<name>`).

    A unit a method has no trials of has no row.
    """
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)

    def row(block: str, suite: str, unit: str, method: str, source: str, measure: str,
            value: float | int | None, trials: int | None, rate: float | None = None) -> None:
        writer.writerow([block, suite, unit, method, source, measure, _num(value),
                         _num(trials), _num(rate)])

    for table in report.suites:
        for unit_row in table.rows:
            for source, tallies in (("ours", unit_row.ours), ("paper", unit_row.paper)):
                for method, t in tallies.items():
                    row("success", table.suite, unit_row.unit, method, source, "successes",
                        t.successes, t.trials, t.rate)
            for method, calls in unit_row.mean_calls.items():
                row("calls", table.suite, unit_row.unit, method, "ours",
                    "mean_calls_completed", calls, unit_row.ours[method].trials)
        for source, spreads in (("ours", table.average), ("paper", table.paper_average)):
            for method, s in spreads.items():
                row("average", table.suite, "", method, source, "mean_rate", s.mean, s.units)
                row("average", table.suite, "", method, source, "std_rate", s.std, s.units)
    for f in report.failures:
        for measure, count in (("failed", f.failed), *f.stages.items(),
                               ("believed_but_failed", f.believed_but_failed),
                               ("failed_but_done", f.failed_but_done)):
            row("failure", f.suite, "", f.method, "ours", measure, count, f.trials)
    for c in report.costs:
        for measure, value in (("tokens", c.tokens), ("wall_s", c.wall_s),
                               ("simulated_s", c.simulated_s),
                               ("trials_per_minute", c.trials_per_minute)):
            row("cost", "", "", c.method, "ours", measure, value, c.trials)
    if report.survival is not None:
        sv = report.survival
        for source, lines, totals in (
                ("ours", sv.ours, sv.ours_trials),
                ("paper", sv.paper, {m: sv.paper_trials for m in sv.paper})):
            for method, counts in lines.items():
                for i, count in enumerate(counts):
                    measure = "_".join(filter(None, ("step", str(i + 1), sv.steps[i])))
                    row("survival", LONG_HORIZON, TASK_C, method, source, measure, count,
                        totals[method], count / totals[method])
    return out.getvalue()


# --- JSON ----------------------------------------------------------------------------------


def _tallies(tallies: Mapping[str, Tally], methods: Sequence[str]) -> dict[str, Any]:
    return {m: (None if m not in tallies else
                {"successes": tallies[m].successes, "trials": tallies[m].trials,
                 "rate": tallies[m].rate}) for m in methods}


def _spread_json(spreads: Mapping[str, Spread], methods: Sequence[str]) -> dict[str, Any]:
    return {m: (None if m not in spreads else
                {"mean_rate": spreads[m].mean, "std_rate": spreads[m].std,
                 "units": spreads[m].units}) for m in methods}


def report_json(report: EvalReport) -> dict[str, Any]:
    """The report as JSON-ready data: every block, a missing cell as null, the paper's
    numbers under `paper_real_robot` keys (null without paper results)."""
    methods = report.methods
    paper = report.has_paper
    suites = []
    for table in report.suites:
        average = None
        if table.suite == INSTANCE_TRANSFER:
            average = {"ours": _spread_json(table.average, methods),
                       "paper_real_robot": _spread_json(table.paper_average, methods)
                       if paper else None}
        suites.append({
            "suite": table.suite,
            "rows": [{"unit": r.unit, "ours": _tallies(r.ours, methods),
                      "paper_real_robot": _tallies(r.paper, methods) if paper else None,
                      "mean_calls_completed": {m: r.mean_calls.get(m) for m in methods}
                      if table.suite == LONG_HORIZON else None}
                     for r in table.rows],
            "average": average,
        })
    survival = None
    if report.survival is not None:
        sv = report.survival
        survival = {
            "steps": [{"step": i + 1, "name": sv.steps[i], "call": call, "atomic_step": atomic}
                      for i, (call, atomic) in enumerate(TASK_C_STEP_CALLS)],
            "ours": {m: None if m not in sv.ours else
                     {"trials": sv.ours_trials[m], "surviving": list(sv.ours[m])}
                     for m in methods},
            "paper_real_robot": {m: None if m not in sv.paper else
                                 {"trials": sv.paper_trials, "surviving": list(sv.paper[m])}
                                 for m in methods} if paper else None,
        }
    return {
        "trials": report.trials, "grounder": report.grounder, "noise": report.noise,
        "methods": list(methods), "suites": suites,
        "failures": [{"suite": f.suite, "method": f.method, "trials": f.trials,
                      "failed": f.failed, "stages": dict(f.stages),
                      "believed_but_failed": f.believed_but_failed,
                      "failed_but_done": f.failed_but_done} for f in report.failures],
        "costs": [{"method": c.method, "trials": c.trials, "tokens": c.tokens,
                   "wall_s": c.wall_s, "simulated_s": c.simulated_s,
                   "trials_per_minute": c.trials_per_minute} for c in report.costs],
        "task_c_survival": survival,
    }
