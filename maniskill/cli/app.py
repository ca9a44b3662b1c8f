"""The typer application `msf`; each command group lives in its own module."""

import typer

app = typer.Typer(
    name="msf",
    help="ManiSkillFormer: compile skill schemas, fill them per object, run them on a robot.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def main() -> None:
    """Entry point of the `msf` console script."""
    app()
