"""The typer application `msf`; each command group lives in its own module.

Command modules import their heavy dependencies inside the command, so that
`msf --help` and `msf compile` start fast.
"""

import os
from typing import Annotated

import typer

from maniskill import __version__
from maniskill.cli import (
    bench_commands,
    dsl_commands,
    fill_commands,
    ground_commands,
    plan_commands,
    run_commands,
    trajectory_commands,
)
from maniskill.cli.eval_commands import eval_app
from maniskill.cli.reporting import MsfGroup
from maniskill.cli.scene_commands import scene_app

app = typer.Typer(
    name="msf",
    help="ManiSkillFormer: compile skill schemas, fill them per object, run them on a robot.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    cls=MsfGroup,
)


def _print_version(asked: bool) -> None:
    if asked:
        typer.echo(f"msf {__version__}")
        raise typer.Exit()


@app.callback()
def _options(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_print_version, is_eager=True, help="Print msf's version."
        ),
    ] = False,
) -> None:
    """The options of `msf` itself (before a command)."""

app.command("compile")(dsl_commands.compile_command)
app.command("check")(dsl_commands.check_command)
app.command("fmt")(dsl_commands.fmt_command)
app.command("skills")(dsl_commands.skills_command)
app.command("plan")(plan_commands.plan_command)
app.command("fill")(fill_commands.fill_command)
app.command("diff")(fill_commands.diff_command)
app.command("trajectory")(trajectory_commands.trajectory_command)
app.command("run")(run_commands.run_command)
app.command("ground")(ground_commands.ground_command)
app.add_typer(scene_app, name="scene")
app.add_typer(bench_commands.bench_app, name="bench")
app.add_typer(eval_app, name="eval")


def headless_rendering() -> None:
    """Without a display, MuJoCo renders offscreen through EGL (before mujoco is imported)."""
    if not os.environ.get("DISPLAY"):
        os.environ.setdefault("MUJOCO_GL", "egl")


def main() -> None:
    """Entry point of the `msf` console script."""
    headless_rendering()
    app()
