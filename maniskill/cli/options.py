"""Options several commands share, and the checks of an output file made before anything runs."""

from pathlib import Path
from typing import Annotated, Any

import typer

#: `--library PATH` (repeatable): the skill and contract sources of a command's library.
LibraryOption = Annotated[
    list[Path] | None,
    typer.Option(
        "--library", exists=True, help="Skill and contract sources (default: as msf compile)."
    ),
]


def seed_option(help: str) -> Any:
    """A `--seed N` option; typer refuses an N below 0 (a usage error, exit code 1)."""
    return typer.Option("--seed", min=0, help=help)


def check_output_file(path: Path | None, option: str, suffix: str | None = None) -> None:
    """Refuses, before anything runs, an output file whose folder does not exist or, when
    `suffix` is given (".png"), whose name ends otherwise; exit code 1."""
    if path is None:
        return
    problem = None
    if suffix is not None and path.suffix.lower() != suffix:
        problem = f"not a {suffix} file; it is written as {suffix[1:].upper()}"
    elif not path.parent.is_dir():
        problem = f"folder '{path.parent}' does not exist"
    if problem is not None:
        typer.echo(f"error: {option} {path}: {problem}", err=True)
        raise typer.Exit(1)
