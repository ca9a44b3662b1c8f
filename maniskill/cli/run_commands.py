"""`msf run "INSTRUCTION"`: Algorithm 1 end to end on the simulated R1-Lite."""

import json
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from maniskill.cli.fill_commands import AgentChoice, make_agent
from maniskill.cli.options import check_output_file, seed_option
from maniskill.cli.reporting import reported_errors

if TYPE_CHECKING:
    from maniskill.execute.run_failure import Stage
    from maniskill.execute.run_session import RunReport


class GrounderChoice(StrEnum):
    """The grounders `msf run` offers (the MuJoCo backend's oracle)."""

    oracle = "oracle"


class BackendChoice(StrEnum):
    """The backends `msf run` offers."""

    mujoco = "mujoco"


class _LiveRows:
    """A live table on stderr: one row per step with its current stage (rich)."""

    def __init__(self, enabled: bool) -> None:
        from rich.console import Console
        from rich.live import Live

        self.console = Console(stderr=True)
        self.rows: dict[int, tuple[str, str]] = {}
        self.prelude = "planning"
        self.live = Live(self.table(), console=self.console, transient=True,
                         refresh_per_second=8) if enabled else None

    def table(self) -> Any:
        from rich.table import Table

        table = Table(title=f"msf run: {self.prelude}", expand=False)
        table.add_column("step", justify="right")
        table.add_column("skill")
        table.add_column("stage")
        for index, (skill, stage) in sorted(self.rows.items()):
            table.add_row(str(index), skill, stage)
        return table

    def __call__(self, index: int, skill: str, stage: "Stage") -> None:
        if index < 0:
            self.prelude = {"plan": "planning", "fill": "filling"}.get(str(stage), str(stage))
        else:
            self.prelude = "running"
            for earlier, (name, state) in list(self.rows.items()):
                if earlier < index and state != "done":
                    self.rows[earlier] = (name, "done")
            self.rows[index] = (skill, str(stage))
        if self.live is not None:
            self.live.update(self.table())

    def finish(self, report: "RunReport") -> None:
        failure = report.failure
        for index, (name, _) in list(self.rows.items()):
            failed = failure is not None and failure.step == index
            self.rows[index] = (name, f"failed at {failure.stage}" if failed and failure
                                else "done")
        self.prelude = "done"
        if self.live is not None:
            self.live.update(self.table())


def _summary(report: "RunReport") -> str:
    data = report.as_dict()
    lines = []
    failure = report.failure
    if failure is not None:
        lines.append(f"failed: {failure}")
    if report.world is not None:
        lines.append(f"world ({data['judge']['source']}): {report.world}")
        if report.final is not None and str(report.final) != str(report.world):
            lines.append(f"  at the end (the verdict latched when it first held): {report.final}")
    else:
        lines.append("world: no success predicate for this task; judged by its post-conditions")
    if report.believed and not report.succeeded:
        lines.append("the run believed it succeeded; the world says no")
    verdict = "succeeded" if report.succeeded else "FAILED"
    lines.append(f"{verdict}: {data['simulated_s']:.1f} s simulated in {data['wall_s']:.1f} s "
                 f"({data['real_time_factor']:.2f}x real time)")
    return "\n".join(lines)


class RunAblation(StrEnum):
    """The paper's ablations as a run takes them."""

    none = "none"
    a1 = "a1"
    a2 = "a2"


def run_command(
    instruction: Annotated[str, typer.Argument(help="What to do, e.g. \"pick the red lego "
                                               "and place it into the black cup\".")],
    scene: Annotated[str, typer.Option("--scene", help="A shipped scene (msf scene list) or "
                                       "a scene file.")] = "tabletop",
    seed: Annotated[int, seed_option("Seed of the layout and the compiler's sampled "
                                     "offsets.")] = 0,
    grounder: Annotated[GrounderChoice, typer.Option(
        "--grounder", help="oracle: exact clouds of the simulated objects.")] =
        GrounderChoice.oracle,
    backend: Annotated[BackendChoice, typer.Option("--backend", help="Where to run.")] =
        BackendChoice.mujoco,
    agent: Annotated[AgentChoice, typer.Option(
        "--agent", help="Who fills: the offline agent, or Claude (needs ANTHROPIC_API_KEY).")] =
        AgentChoice.offline,
    ablation: Annotated[RunAblation, typer.Option(
        "--ablation", help="a1: the grounder is not shown the contract (keypoint labels "
        "only); a2: fill each step without its meta-skill context.")] = RunAblation.none,
    artifacts: Annotated[Path, typer.Option("--artifacts", help="Where filled artifacts are "
                                            "cached (read, and written on a miss).")] =
        Path("skills/filled"),
    record: Annotated[Path | None, typer.Option("--record", help="Record the run to this "
                                                "MP4.")] = None,
    viewer: Annotated[bool, typer.Option("--viewer", help="Watch the run in MuJoCo's viewer, "
                                         "at real time (needs a display).")] = False,
    refill: Annotated[bool, typer.Option("--refill", help="Fill every step again, "
                                         "overwriting cached artifacts (an invalid cached "
                                         "file is refused without it).")] = False,
    trace: Annotated[Path | None, typer.Option("--trace", help="Write the run's trace (JSON) "
                                               "here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the trace as one JSON "
                                          "document.")] = False,
) -> None:
    """Run an instruction on the simulated R1-Lite: plan, fill, and for every atomic step
    ground, check its pre-conditions, compile, validate, execute and check its
    post-conditions; the scene's success predicate judges the result.

    Exit code 0 when the task succeeded, 2 when it failed (the step and stage are shown),
    1 for bad input (an unknown scene or object, an instruction the planner refuses).
    """
    check_output_file(record, "--record")
    check_output_file(trace, "--trace")
    if viewer:
        from maniskill.backends.mujoco.live_viewer import display_error

        reason = display_error()
        if reason is not None:
            typer.echo(f"error: {reason}", err=True)
            raise typer.Exit(1)
    from maniskill.artifacts.atomic_write import write_atomic
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.execute.run_session import RunRequest, run_instruction
    from maniskill.robot.robot_model import load_robot_model

    request = RunRequest(instruction, scene, seed, grounder.value, agent.value, ablation.value,
                         artifacts, backend=backend.value, record=record, viewer=viewer,
                         refill=refill)
    rows = _LiveRows(enabled=not as_json)
    with reported_errors():
        library = load_skill_library(None).library
        if rows.live is not None:
            rows.live.start()
        try:
            report = run_instruction(request, library, load_robot_model(),
                                     make_agent(agent.value, None), rows)
        finally:
            if rows.live is not None:
                rows.live.stop()
        rows.finish(report)
        document = report.as_dict()
        if trace is not None:
            write_atomic(trace, json.dumps(document, indent=2) + "\n")
    if as_json:
        typer.echo(json.dumps(document, indent=2))
    else:
        if rows.live is not None:
            rows.console.print(rows.table())
        typer.echo(_summary(report))
    raise typer.Exit(0 if report.succeeded else 2)
