"""How the CLI reports errors: the one place a `ManiskillError` becomes an exit code."""

from collections.abc import Iterator
from contextlib import contextmanager

import typer

from maniskill.exceptions import ManiskillError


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
