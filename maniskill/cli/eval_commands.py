"""`msf eval [SUITE...]`, `msf eval report DIR`, `msf eval export DIR --jsonl FILE`: the
paper's suites with its ablations, reproducible, resumable and parallel."""

import json
import os
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from maniskill.cli.options import check_output_file
from maniskill.cli.reporting import MsfGroup, reported_errors

if TYPE_CHECKING:
    from maniskill.eval.eval_run import EvalProgress
    from maniskill.eval.trial_result import TrialResult


class EvalGroup(MsfGroup):
    """`msf eval ARGS` is `msf eval run ARGS` unless ARGS start with a subcommand (or ask
    for help), so that `msf eval instance_transfer` and `msf eval report DIR` both read
    as written."""

    def parse_args(self, ctx: Any, args: list[str]) -> list[str]:
        if not args or (args[0] not in self.commands and args[0] not in ("--help", "-h")):
            args = ["run", *args]
        return super().parse_args(ctx, args)


eval_app = typer.Typer(
    help="Run the paper's three suites (instance_transfer, functional, long_horizon) with "
    "its ablations in MuJoCo, and report on the results. `msf eval [SUITE...]` runs them "
    "(as `msf eval run`); `msf eval report DIR` and `msf eval export DIR` read a results "
    "folder.",
    cls=EvalGroup,
)


def _list(text: str) -> tuple[str, ...]:
    return tuple(t.strip() for t in text.split(",") if t.strip())


class _ProgressBar:
    """A rich progress bar on stderr: trials done, successes so far, ETA."""

    def __init__(self, enabled: bool) -> None:
        from rich.console import Console
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        self.progress = Progress(
            TextColumn("msf eval"), BarColumn(), MofNCompleteColumn(),
            TextColumn("{task.fields[success]}"), TextColumn("{task.fields[last]}"),
            TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
            console=Console(stderr=True), disable=not enabled, transient=False)
        self.task: Any = None

    def __call__(self, state: "EvalProgress", result: "TrialResult | None") -> None:
        success = f"success {state.successes}/{state.finished}"
        if self.task is None:
            self.task = self.progress.add_task("eval", total=state.planned,
                                               completed=state.skipped, success=success,
                                               last="")
            self.progress.start()
        last = "" if result is None else (f"{result.suite}/{result.unit}#{result.index} "
                                          f"{result.method}: {result.stage}")
        self.progress.update(self.task, completed=state.finished, success=success, last=last)

    def stop(self) -> None:
        """Leaves the bar where it is (nothing is printed when it never started)."""
        if self.task is not None:
            self.progress.stop()


@eval_app.command("run")
def eval_run_command(
    suites: Annotated[list[str] | None, typer.Argument(
        help="Suites to run: instance_transfer, functional, long_horizon (default: all).",
        show_default=False)] = None,
    method: Annotated[str, typer.Option(
        "--method", help="Methods, comma-separated: full (the paper's), a1 (no contract: "
        "the grounder gets only keypoint labels), a2 (independent generation).")] =
        "full,a1,a2",
    grounder: Annotated[str, typer.Option(
        "--grounder", help="oracle: exact clouds of the simulated objects.")] = "oracle",
    noise: Annotated[str, typer.Option("--noise", help="Depth noise: none.")] = "none",
    trials: Annotated[int | None, typer.Option(
        "--trials", help="Trials per group or task (default: the paper's, from "
        "examples/instructions/paper_suites.yaml).", show_default=False)] = None,
    first_seed: Annotated[int, typer.Option(
        "--first-seed", min=0, help="Trial k uses layout seed S+k, for every method.")] = 0,
    workers: Annotated[int, typer.Option(
        "--workers", min=1, help="Worker processes (each loads the library once).")] =
        max(1, min(2, os.cpu_count() or 1)),
    ray: Annotated[str | None, typer.Option(
        "--ray", help="Run trials as Ray tasks on an existing cluster: auto or its "
        "address (needs the ray extra).", show_default=False)] = None,
    out: Annotated[Path, typer.Option(
        "--out", help="Results folder (one SQLite database; rerunning skips what is "
        "done).")] = Path("eval-results"),
    artifacts: Annotated[Path, typer.Option(
        "--artifacts", help="Where filled artifacts are cached.")] = Path("skills/filled"),
    trial_timeout: Annotated[float, typer.Option(
        "--trial-timeout", min=1.0, help="A trial past this many wall seconds is recorded "
        "as a timeout (a hang guard; results never depend on it).")] = 600.0,
    as_json: Annotated[bool, typer.Option(
        "--json", help="Print per suite, task and method: trials, successes, success "
        "rate.")] = False,
) -> None:
    """Run the suites' trials in MuJoCo physics, judged by the scenes' success predicates.

    Every trial's result is committed to OUT/results.sqlite as it ends: Ctrl-C or a crash
    loses no finished trial, and the same command again goes on where it stopped. A
    results folder made by other code, library, artifacts, robot, scenes or seeds is
    refused. Exit code 0 when every trial ran (whatever their success), 1 for bad input.
    """
    from maniskill.eval.eval_run import EvalRequest, run_eval, summary

    request = EvalRequest(out=out, suites=tuple(suites) if suites else EvalRequest.suites,
                          methods=_list(method), grounder=grounder, noise=noise,
                          trials=trials, first_seed=first_seed, workers=workers, ray=ray,
                          artifacts=artifacts, trial_timeout_s=trial_timeout)
    bar = _ProgressBar(enabled=not as_json)
    with reported_errors():
        try:
            results = run_eval(request, bar)
        except KeyboardInterrupt:
            bar.stop()
            typer.echo(f"stopped: every finished trial is in {out}; run the same command "
                       "again to go on", err=True)
            raise typer.Exit(130) from None
        finally:
            bar.stop()
    table = summary(results)
    if as_json:
        typer.echo(json.dumps(table, indent=2))
        return
    for suite, units in table.items():
        for unit, methods in units.items():
            cells = ", ".join(f"{m} {c['successes']} of {c['trials']}"
                              for m, c in methods.items())
            typer.echo(f"{suite} {unit}: {cells}")
    typer.echo(f"results: {out} (msf eval report {out})")


class ReportFormat(StrEnum):
    """What `msf eval report` prints."""

    md = "md"
    csv = "csv"
    json = "json"


def _results_of(source: Path) -> "list[TrialResult]":
    """The results in a results folder or in an exported JSON Lines file."""
    from maniskill.eval.eval_export import read_jsonl
    from maniskill.eval.results_db import ResultsDatabase

    if source.is_file():
        return read_jsonl(source)[1]
    database = ResultsDatabase.open(source)
    try:
        return list(database.results())
    finally:
        database.close()


@eval_app.command("report")
def eval_report_command(
    source: Annotated[Path, typer.Argument(
        help="A results folder (msf eval --out) or an export (msf eval export --jsonl).")],
    output_format: Annotated[ReportFormat, typer.Option(
        "--format", help="md: tables in the paper's layout; csv: one long table; json.")] =
        ReportFormat.md,
    plots: Annotated[Path | None, typer.Option(
        "--plots", help="Also draw success_by_group.png and task_c_survival.png (when "
        "Task C ran) into this folder.", show_default=False)] = None,
) -> None:
    """Report on a results folder: success per group or task and method with the paper's
    real-robot numbers in columns of their own, where every failed trial stopped (and the
    runs that believed they succeeded while the world says no), tokens, wall and simulated
    time, and Task C's survival after each of the paper's 11 steps."""
    from maniskill.eval.eval_plots import plot_success_by_unit, plot_task_c_survival
    from maniskill.eval.eval_report import build_report, render_csv, render_markdown, report_json
    from maniskill.eval.paper_results import load_paper_results

    with reported_errors():
        report = build_report(_results_of(source), load_paper_results())
        if plots is not None:
            plot_success_by_unit(report, plots / "success_by_group.png")
            if report.survival is not None:
                plot_task_c_survival(report, plots / "task_c_survival.png")
    if output_format is ReportFormat.json:
        typer.echo(json.dumps(report_json(report), indent=2))
    elif output_format is ReportFormat.csv:
        typer.echo(render_csv(report), nl=False)
    else:
        typer.echo(render_markdown(report), nl=False)


@eval_app.command("export")
def eval_export_command(
    folder: Annotated[Path, typer.Argument(help="A results folder (msf eval --out).")],
    jsonl: Annotated[Path, typer.Option(
        "--jsonl", help="The file to write: its provenance, then one trial per line "
        "(reviewable text, for results/).")],
) -> None:
    """Write a results folder as JSON Lines, the committed form of results."""
    from maniskill.eval.eval_export import export_folder

    check_output_file(jsonl, "--jsonl")
    with reported_errors():
        count = export_folder(folder, jsonl)
    typer.echo(f"wrote {count} trials to {jsonl}")
