"""How the CLI reports errors: the one place a `ManiskillError` becomes an exit code.

Exit codes: 1 bad input (a `ManiskillError` of input, an OSError, and typer's own usage
errors: an unknown option, a missing argument, a value out of range), 2 the robot task
failed.
"""

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import typer
from typer._click.exceptions import UsageError  # click, as typer vendors it (typer >= 0.26)
from typer.core import TyperGroup

from maniskill.exceptions import ManiskillError


@contextmanager
def _usage_exit_code() -> Iterator[None]:
    try:
        yield
    except UsageError as error:
        error.exit_code = 1
        raise


class MsfGroup(TyperGroup):
    """typer's command group, but a usage error exits with 1 (bad input), not click's 2:
    2 is the code of a failed robot task. Every `typer.Typer` of msf is made with it."""

    def make_context(
        self, info_name: str | None, args: list[str], parent: Any = None, **extra: Any
    ) -> Any:
        with _usage_exit_code():
            return super().make_context(info_name, args, parent, **extra)

    def invoke(self, ctx: Any) -> Any:
        with _usage_exit_code():
            return super().invoke(ctx)


def render_error(error: ManiskillError) -> str:
    """The text a user sees for `error` (diagnostics with source lines and carets)."""
    render = getattr(error, "render", None)
    return render() if callable(render) else f"error: {error}"


@contextmanager
def reported_errors() -> Iterator[None]:
    """Turns a `ManiskillError` into its message on stderr and `typer.Exit(code)`.

    OSErrors (a folder that cannot be written, a disk full) are reported the
    same way with exit code 1.
    """
    try:
        yield
    except ManiskillError as error:
        typer.echo(render_error(error), err=True)
        raise typer.Exit(error.exit_code) from None
    except OSError as error:
        where = f" {error.filename}" if error.filename else ""
        typer.echo(f"error:{where}: {error.strerror or error}", err=True)
        raise typer.Exit(1) from None
