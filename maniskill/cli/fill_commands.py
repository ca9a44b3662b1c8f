"""`msf fill` and `msf diff`: fill one skill-object pair; compare two artifacts."""

import json
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from maniskill.cli.options import LibraryOption
from maniskill.cli.reporting import reported_errors

if TYPE_CHECKING:
    from maniskill.fill.agent import Agent


class AgentChoice(StrEnum):
    """The agents `msf fill` can use."""

    offline = "offline"
    anthropic = "anthropic"


class FillAblation(StrEnum):
    """The ablations that change a fill (a1 only changes perception)."""

    none = "none"
    a2 = "a2"


def make_agent(name: str, model: str | None) -> "Agent":
    """The agent called `name` (imports the Anthropic SDK only when asked for)."""
    if name == "anthropic":
        from maniskill.fill.anthropic_agent import AnthropicAgent

        return AnthropicAgent(model=model) if model else AnthropicAgent()
    from maniskill.fill.offline_agent import OfflineAgent

    return OfflineAgent()


def fill_command(
    skill: Annotated[str, typer.Argument(help="An atomic skill, e.g. Grasp.")],
    obj: Annotated[str, typer.Argument(metavar="OBJECT", help='The object, e.g. "black cup".')],
    meta: Annotated[
        str | None, typer.Option("--in", help="The meta skill the step belongs to, e.g. Pour.")
    ] = None,
    index: Annotated[
        int | None,
        typer.Option(
            "--index",
            min=0,
            help="The step's place in the meta skill (default: the first step that is SKILL).",
        ),
    ] = None,
    target: Annotated[str | None, typer.Option("--target", help="The target object.")] = None,
    mode: Annotated[
        str | None, typer.Option("--mode", help="The skill's mode (default: the rule's).")
    ] = None,
    hint: Annotated[
        list[str] | None, typer.Option("--hint", help='A part hint, e.g. "handle" (repeatable).')
    ] = None,
    kappa: Annotated[
        str | None,
        typer.Option("--kappa", help="The object's category: rigidity=..,size=..,shape=.."),
    ] = None,
    agent: Annotated[
        AgentChoice,
        typer.Option(
            "--agent", help="Who fills: the offline agent, or Claude (needs ANTHROPIC_API_KEY)."
        ),
    ] = AgentChoice.offline,
    model: Annotated[
        str | None,
        typer.Option(
            "--model", help="The Claude model (default: MSF_ANTHROPIC_MODEL or claude-sonnet-5)."
        ),
    ] = None,
    ablation: Annotated[
        FillAblation,
        typer.Option("--ablation", help="a2: fill without the meta-skill context."),
    ] = FillAblation.none,
    out: Annotated[Path, typer.Option("--out", help="Artifact root.")] = Path("skills/filled"),
    refill: Annotated[
        bool,
        typer.Option(
            "--refill",
            help="Fill again and overwrite the artifact on disk, even one that fails "
            "validation (without it, such a file is refused).",
        ),
    ] = False,
    library: LibraryOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """Fill one skill-object pair into a versioned FilledSkill artifact.

    The contract agent fills the contract's blanks, then the skill agent the
    template's; the result is validated and written to
    OUT/SKILL/OBJECT--DIGEST.yaml. Filling again with the same inputs is a cache
    hit: no agent call, the file unchanged. A file there that fails validation is
    refused (exit code 1) unless --refill is given.
    """
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.fill.fill_request import Kappa
    from maniskill.fill.filler import fill, request_for_step

    with reported_errors():
        skills = load_skill_library(library).library
        request = request_for_step(
            skills,
            skill,
            obj,
            meta=meta,
            index=index,
            target=target,
            mode=mode,
            hints=tuple(hint or ()),
            kappa=Kappa.parse(kappa) if kappa else None,
            ablation=ablation.value,
        )
        result = fill(request, skills, make_agent(agent.value, model), out, refill)
    if as_json:
        typer.echo(json.dumps(result.as_dict(), indent=2))
        return
    tokens = result.tokens["contract"] + result.tokens["skill"]
    typer.echo(f"{result.path} (cache {result.cache}, {tokens} tokens)")
    if result.document["provenance"].get("kappa_source") == "default":
        typer.echo(f"warning: nothing tells what {obj!r} is (no object-family word in its "
                   "name, no --kappa): it was described as a generic object; give --kappa "
                   "shape=...,size=... to say", err=True)


def diff_command(
    before: Annotated[Path, typer.Argument(metavar="A.yaml", help="The first artifact.")],
    after: Annotated[Path, typer.Argument(metavar="B.yaml", help="The second artifact.")],
    exit_code: Annotated[
        bool,
        typer.Option("--exit-code", help="Exit 1 when the files differ, 0 when not (as git)."),
    ] = False,
) -> None:
    """Show what differs between two artifacts of one kind, field path by field path.

    For example `spec.contract.normal.constraint: upright → horizontal`. Empty files and
    two artifacts of different kinds are refused (exit code 1).
    """
    from maniskill.artifacts.artifact_diff import diff_files

    with reported_errors():
        changes = diff_files(before, after)
    if not changes:
        typer.echo("no differences")
    for change in changes:
        typer.echo(str(change))
    if exit_code and changes:
        raise typer.Exit(1)
