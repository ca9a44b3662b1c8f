"""`msf compile`, `msf check`, `msf fmt` and `msf skills`: the DSL commands."""

import difflib
import json
from pathlib import Path
from typing import Annotated, Any

import typer

from maniskill.cli.reporting import reported_errors

PathsArg = Annotated[
    list[Path] | None,
    typer.Argument(
        help="Skill (.skill) and contract (.contract) files or folders. "
        "Default: skills/ and contracts/ here, else the library shipped with msf.",
        show_default=False,
        exists=True,
    ),
]


def compile_command(
    paths: PathsArg = None,
    out: Annotated[
        Path, typer.Option("--out", "-o", help="Output folder.", show_default=True)
    ] = Path("build"),
) -> None:
    """Compile skill and contract sources into OUT/skill_library.yaml and JSON Schemas.

    Writes OUT/skill_library.yaml (kind SkillLibrary, with the schema hash) and
    OUT/schemas/SkillLibrary.schema.json and OUT/schemas/FilledSkill.schema.json.
    On any error, sources that define no skill included, nothing is written and the
    exit code is 1.
    """
    from maniskill.cli.library_sources import library_sources
    from maniskill.dsl.library_compiler import compile_library

    with reported_errors():
        result = compile_library(library_sources(paths), out)
    library = result.library
    typer.echo(
        f"compiled {len(library.atomic)} atomic and {len(library.meta)} meta skills "
        f"from {len(library.sources)} files ({result.schema_hash[:19]}…)"
    )
    for path in result.files:
        typer.echo(f"  wrote {path}")


def check_command(paths: PathsArg = None) -> None:
    """Check sources and print every diagnostic; write nothing.

    Exit code 0 when the library is valid, 1 otherwise (sources that define no skill
    included).
    """
    from maniskill.artifacts.skill_library_document import schema_hash
    from maniskill.cli.library_sources import load_skill_library

    with reported_errors():
        loaded = load_skill_library(paths)
    library = loaded.library
    typer.echo(
        f"ok: {len(library.atomic)} atomic skills, {len(library.meta)} meta skills, "
        f"{len(library.predicates)} predicates in {len(loaded.files)} files "
        f"({schema_hash(library)[:19]}…)"
    )


def fmt_command(
    paths: PathsArg = None,
    check: Annotated[
        bool, typer.Option("--check", help="Change nothing; exit 1 if a file would change.")
    ] = False,
    diff: Annotated[bool, typer.Option("--diff", help="Print what would change.")] = False,
) -> None:
    """Rewrite sources in the canonical layout, keeping comments.

    Only files that parse are formatted; on a syntax error nothing is written.
    """
    from maniskill.artifacts.atomic_write import write_atomic
    from maniskill.cli.library_sources import library_sources
    from maniskill.dsl.formatter import format_file
    from maniskill.dsl.loader import parse_paths

    with reported_errors():
        files, lines = parse_paths(library_sources(paths))
        changed: list[tuple[str, str, str]] = []
        for file in files:
            before = "\n".join(lines[file.path])
            after = format_file(file)
            if after != before:
                changed.append((file.path, before, after))
        for path, before, after in changed:
            if diff:
                typer.echo(
                    "".join(
                        difflib.unified_diff(
                            before.splitlines(keepends=True),
                            after.splitlines(keepends=True),
                            fromfile=path,
                            tofile=f"{path} (formatted)",
                        )
                    ),
                    nl=False,
                )
            if check or diff:
                typer.echo(f"would reformat {path}", err=True)
            else:
                write_atomic(Path(path), after)
                typer.echo(f"reformatted {path}")
    unchanged = len(files) - len(changed)
    if check or diff:
        typer.echo(f"{len(changed)} would change, {unchanged} already formatted", err=True)
        if changed and check:
            raise typer.Exit(1)
    else:
        typer.echo(f"{len(changed)} reformatted, {unchanged} unchanged")


def _skills_data(paths: list[Path] | None) -> dict[str, Any]:
    from maniskill.artifacts.skill_library_document import schema_hash
    from maniskill.cli.library_sources import load_skill_library

    library = load_skill_library(paths).library
    return {
        "schema_hash": schema_hash(library),
        "atomic": [
            {
                "name": s.name,
                "roles": [r.name + ("?" if r.optional else "") for r in s.roles],
                "contact": s.contact,
                "arms": s.arms,
                "modes": list(s.modes),
                "stages": [st.name for st in s.stages],
                "verbs": list(s.verbs),
                "keypoints": [k.label for k in s.contract.keypoints],
                "slots": list(s.slots()),
                "needs": [
                    {"name": n.name, "mode": n.mode, "on": n.role, "why": n.why,
                     "normal": n.normal, "keypoints": dict(n.keypoints)}
                    for n in s.needs
                ],
            }
            for s in library.atomic.values()
        ],
        "meta": [
            {
                "name": m.name,
                "roles": [r.name + ("?" if r.optional else "") for r in m.roles],
                "rule": [str(c) for c in m.body],
                "atomic": [str(c) for c in m.atomic],
                "verbs": list(m.verbs),
                "arms": m.arms,
            }
            for m in library.meta.values()
        ],
        "predicates": [
            {"name": p.name, "params": list(p.params), "means": p.definition(),
             "text": p.meaning}
            for p in library.predicates.values()
        ],
    }


def skills_command(
    paths: PathsArg = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """List the atomic and meta skills, their decompositions and verbs."""
    with reported_errors():
        data = _skills_data(paths)
    if as_json:
        typer.echo(json.dumps(data, indent=2))
        return
    typer.echo("Atomic skills")
    width = max((len(f"{s['name']}({', '.join(s['roles'])})") for s in data["atomic"]), default=0)
    for s in data["atomic"]:
        head = f"{s['name']}({', '.join(s['roles'])})".ljust(width)
        modes = f"  modes: {' | '.join(s['modes'])}" if s["modes"] else ""
        typer.echo(
            f"  {head}  {s['contact']:<11} {s['arms']:<6}  {len(s['stages'])} stages, "
            f"{len(s['slots'])} slots{modes}  verbs: {', '.join(s['verbs']) or '-'}"
        )
        for n in s["needs"]:
            when = f" when {n['mode']}" if n["mode"] else ""
            asks = [f"normal {n['normal']}"] if n["normal"] else []
            asks += list(n["keypoints"])
            typer.echo(f"      needs {n['name']}{when} of the grasp of {n['on']}: "
                       f"{', '.join(asks)}")
    typer.echo("Meta skills")
    for m in data["meta"]:
        typer.echo(f"  {m['name']}({', '.join(m['roles'])}) = {' -> '.join(m['rule'])}")
        if m["atomic"] != m["rule"]:
            typer.echo(f"      expands to: {' -> '.join(m['atomic'])}")
        typer.echo(f"      verbs: {', '.join(m['verbs']) or '-'}")
        if m["arms"] != "single":
            typer.echo(f"      arms: {m['arms']}")
    typer.echo("Predicates")
    for p in data["predicates"]:
        typer.echo(f"  {p['name']}({', '.join(p['params'])}) = {p['means']}")
