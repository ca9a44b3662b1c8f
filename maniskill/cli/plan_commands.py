"""`msf plan`: an instruction as skill calls and atomic steps."""

import json
from pathlib import Path
from typing import Annotated

import typer

from maniskill.cli.reporting import reported_errors


def _args(held: str | None, target: str | None) -> str:
    parts = [f"held={held}"] if held else []
    if target:
        parts.append(f"target={target}")
    return ", ".join(parts)


def plan_command(
    instruction: Annotated[
        str,
        typer.Argument(
            help='The instruction, e.g. "pick the red lego and place it into the black cup".'
        ),
    ],
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    library: Annotated[
        list[Path] | None,
        typer.Option("--library", help="Skill and contract sources (default: as msf compile)."),
    ] = None,
) -> None:
    """Plan an instruction: its skill-object calls and their atomic steps.

    Verbs come from the skills' `verbs:`; clauses split on commas, "then",
    full stops and "and" before a verb. Exit code 1 names the span that could
    not be planned, with its column.
    """
    from maniskill.dsl.library_compiler import default_sources
    from maniskill.dsl.loader import load_library
    from maniskill.plan.planner import plan_instruction

    with reported_errors():
        skills = load_library(list(library) if library else default_sources()).library
        program = plan_instruction(instruction, skills)
    if as_json:
        typer.echo(json.dumps(program.as_dict(), indent=2))
        return
    typer.echo(f"calls ({len(program.calls)}):")
    for i, call in enumerate(program.calls):
        hints = f"  hints: {', '.join(call.hints)}" if call.hints else ""
        typer.echo(f"  {i:>2}  {call.skill}({_args(call.held, call.target)}){hints}")
    typer.echo(f"atomic steps ({len(program.atomic)}):")
    for i, step in enumerate(program.atomic):
        origin = f"{step.meta}[{step.index}]" if step.meta else "atomic"
        mode = f" [{step.mode}]" if step.mode else ""
        head = f"{step.skill}{mode}({_args(step.held, step.target)})"
        typer.echo(f"  {i:>2}  {head:<48} call {step.call}, {origin}")
