"""typer's usage errors exit with 1 (bad input), never 2 (the code of a failed task)."""

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()


@pytest.mark.parametrize(
    ("args", "stderr"),
    [
        (["compile", "--bogus"],
         "Usage: msf compile [OPTIONS] [paths]...\nTry 'msf compile --help' for help.\n\n"
         "Error: No such option: --bogus (Possible options: --out)\n"),
        (["trajectory"],
         "Usage: msf trajectory [OPTIONS] {GROUNDED.yaml}\n"
         "Try 'msf trajectory --help' for help.\n\nError: Missing argument 'GROUNDED.yaml'.\n"),
        (["compiel"],
         "Usage: msf [OPTIONS] COMMAND [ARGS]...\nTry 'msf --help' for help.\n\n"
         "Error: No such command 'compiel'. Did you mean 'compile'?\n"),
        (["bench", "dls"],
         "Usage: msf bench [OPTIONS] COMMAND [ARGS]...\nTry 'msf bench --help' for help.\n\n"
         "Error: No such command 'dls'. Did you mean 'dsl'?\n"),
    ],
)
def test_usage_errors_exit_1(args: list[str], stderr: str) -> None:
    result = runner.invoke(app, args)
    assert result.exit_code == 1
    assert result.stderr == stderr
    assert result.stdout == ""


def test_help_still_exits_0() -> None:
    result = runner.invoke(app, ["compile", "--help"])
    assert result.exit_code == 0
    assert result.stdout.startswith("Usage: msf compile [OPTIONS] [paths]...")
