"""`msf plan`: an instruction as skill calls and atomic steps."""

import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from maniskill.cli.options import LibraryOption
from maniskill.cli.reporting import reported_errors

if TYPE_CHECKING:
    from maniskill.fill.filler import FillResult
    from maniskill.library import SkillLibrary
    from maniskill.plan.program import Program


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
    library: LibraryOption = None,
    fill_steps: Annotated[
        bool,
        typer.Option(
            "--fill", help="Also fill every atomic step into skills/filled/ (see msf fill)."
        ),
    ] = False,
    agent: Annotated[
        str, typer.Option("--agent", help="With --fill: offline or anthropic.")
    ] = "offline",
    ablation: Annotated[str, typer.Option("--ablation", help="With --fill: none or a2.")] = "none",
    out: Annotated[Path, typer.Option("--out", help="With --fill: artifact root.")] = Path(
        "skills/filled"
    ),
    scene: Annotated[str | None, typer.Option(
        "--scene", help="A scene (msf scene list, or a file) whose objects say what "
        "'both cones' or 'all the legos' are.")] = None,
) -> None:
    """Plan an instruction: its skill-object calls and their atomic steps.

    Verbs come from the skills' `verbs:`; clauses split on commas, "then",
    full stops and "and" before a verb. Exit code 1 names the span that could
    not be planned, with its column.
    """
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.plan.planner import plan_instruction

    with reported_errors():
        skills = load_skill_library(library).library
        program = plan_instruction(instruction, skills,
                                   _scene_names(scene) if scene is not None else None)
        filled = _fill(program, skills, agent, ablation, out) if fill_steps else []
    if as_json:
        data = program.as_dict()
        if fill_steps:
            data["filled"] = [r.as_dict() for r in filled]
        typer.echo(json.dumps(data, indent=2))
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
    if fill_steps:
        typer.echo(f"filled ({len(filled)}):")
        for i, result in enumerate(filled):
            typer.echo(f"  {i:>2}  {result.path} (cache {result.cache})")


def _fill(
    program: "Program", skills: "SkillLibrary", agent: str, ablation: str, out: Path
) -> list["FillResult"]:
    from maniskill.artifacts.ablations import FILLED_ABLATIONS
    from maniskill.cli.fill_commands import make_agent
    from maniskill.exceptions import FillError
    from maniskill.fill.program_filler import fill_program

    if agent not in ("offline", "anthropic"):
        raise FillError(f"unknown agent {agent!r}; known: offline, anthropic")
    if ablation not in FILLED_ABLATIONS:
        raise FillError(f"unknown ablation {ablation!r} for filling; "
                        f"known: {', '.join(FILLED_ABLATIONS)}")
    with typer.progressbar(length=len(program.atomic), label="filling", file=None) as bar:
        return fill_program(
            program,
            skills,
            make_agent(agent, None),
            out,
            ablation,
            progress=lambda *_: bar.update(1),
        )


def _scene_names(scene: str) -> "Callable[[str], list[str]]":
    """What a scene's objects answer to a name (its ids that the name fits)."""
    from maniskill.execute.object_names import SceneObjects
    from maniskill.sim.objects.object_library import load_object_library
    from maniskill.sim.scene_spec import find_scene, load_scene_spec

    objects = load_object_library()
    spec = load_scene_spec(find_scene(scene), objects)
    return SceneObjects(spec.name, {p.id: objects.get(p.object) for p in spec.objects}).matching
