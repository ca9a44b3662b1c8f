"""Every integer option is range-checked by typer: a clear message and exit code 1."""

from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = str(ROOT / "examples" / "grounded" / "pick_red_lego.yaml")
runner = CliRunner()


@pytest.mark.parametrize(
    ("args", "usage", "message"),
    [
        (["scene", "show", "tabletop", "--out", "x.png", "--seed", "-1"],
         "msf scene show [OPTIONS] {name}",
         "Invalid value for '--seed': Input should be greater than or equal to 0"),
        (["trajectory", EXAMPLE, "--seed", "-1"], "msf trajectory [OPTIONS] {GROUNDED.yaml}",
         "Invalid value for '--seed': Input should be greater than or equal to 0"),
        (["bench", "sim", "--seed", "-1"], "msf bench sim [OPTIONS]",
         "Invalid value for '--seed': Input should be greater than or equal to 0"),
        (["run", "press the push button", "--seed", "-1"], "msf run [OPTIONS] {instruction}",
         "Invalid value for '--seed': Input should be greater than or equal to 0"),
        (["fill", "Grasp", "cup", "--index", "-1"], "msf fill [OPTIONS] {skill} {OBJECT}",
         "Invalid value for '--index': Input should be greater than or equal to 0"),
        (["bench", "compile", "--seeds", "0"], "msf bench compile [OPTIONS]",
         "Invalid value for '--seeds': Input should be greater than or equal to 1"),
        (["bench", "dsl", "--runs", "1001"], "msf bench dsl [OPTIONS] [paths]...",
         "Invalid value for '--runs': Input should be less than or equal to 1000"),
        (["scene", "show", "tabletop", "--out", "x.png", "--width", "8"],
         "msf scene show [OPTIONS] {name}",
         "Invalid value for '--width': Input should be greater than or equal to 16"),
    ],
)
def test_an_integer_out_of_range_is_exit_1(args: list[str], usage: str, message: str) -> None:
    result = runner.invoke(app, args)
    assert result.exit_code == 1
    command = usage.split(" [")[0]
    assert result.stderr == (
        f"Usage: {usage}\nTry '{command} --help' for help.\n\nError: {message}\n"
    )
    assert result.stdout == ""

