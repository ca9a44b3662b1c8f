"""Sources that define no skill are refused (exit code 1) by every command that loads a
library, naming the paths that held none; nothing is written."""

from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()


@pytest.fixture
def empty(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The cwd, with an empty skill file and an empty folder."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "empty.skill").write_text("")
    (tmp_path / "nothing").mkdir()
    return tmp_path


@pytest.mark.parametrize("command", ["compile", "check", "skills"])
def test_compile_check_and_skills_refuse_an_empty_library(empty: Path, command: str) -> None:
    result = runner.invoke(app, [command, "empty.skill", "nothing"])
    assert result.exit_code == 1
    assert result.stderr == (
        "error: no skill defined in empty.skill, nothing (no .skill or .contract file); "
        "a library needs at least one skill\n"
    )
    assert result.stdout == ""
    assert sorted(p.name for p in empty.iterdir()) == ["empty.skill", "nothing"]


def test_an_empty_folder_alone(empty: Path) -> None:
    result = runner.invoke(app, ["compile", "nothing", "--out", "out"])
    assert result.exit_code == 1
    assert result.stderr == (
        "error: no skill defined in nothing (no .skill or .contract file); "
        "a library needs at least one skill\n"
    )
    assert not (empty / "out").exists()


def test_plan_with_an_empty_library(empty: Path) -> None:
    result = runner.invoke(app, ["plan", "pick the cup", "--library", "empty.skill"])
    assert result.exit_code == 1
    assert result.stderr == (
        "error: no skill defined in empty.skill; a library needs at least one skill\n"
    )


def test_a_missing_library_path_is_said_plainly(empty: Path) -> None:
    result = runner.invoke(app, ["plan", "pick the cup", "--library", "gone.skill"])
    assert result.exit_code == 1
    assert result.stderr.endswith(
        "Error: Invalid value for '--library': path 'gone.skill' does not exist.\n"
    )
