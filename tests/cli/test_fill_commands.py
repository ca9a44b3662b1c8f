"""`msf diff` (one kind, no empty files, --exit-code) and `msf fill` (--refill, meta skills
and misspelt ones said, objects nothing describes warned of, target points named by the
target)."""

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()

FILLED = "apiVersion: maniskill/v1\nkind: FilledSkill\nspec: {contract: {normal: upright}}\n"


@pytest.fixture
def files(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a.yaml").write_text(FILLED)
    (tmp_path / "b.yaml").write_text(FILLED.replace("upright", "horizontal"))
    (tmp_path / "library.yaml").write_text("apiVersion: maniskill/v1\nkind: SkillLibrary\n")
    (tmp_path / "empty.yaml").write_text("# nothing here\n")
    return tmp_path


def test_diff_prints_the_changed_fields(files: Path) -> None:
    result = runner.invoke(app, ["diff", "a.yaml", "b.yaml"])
    assert result.exit_code == 0
    assert result.stdout == "spec.contract.normal: upright → horizontal\n"


def test_diff_exit_code_is_1_when_the_files_differ(files: Path) -> None:
    differ = runner.invoke(app, ["diff", "--exit-code", "a.yaml", "b.yaml"])
    assert (differ.exit_code, differ.stdout) == (1, "spec.contract.normal: upright → horizontal\n")
    same = runner.invoke(app, ["diff", "--exit-code", "a.yaml", "a.yaml"])
    assert (same.exit_code, same.stdout) == (0, "no differences\n")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["a.yaml", "library.yaml"],
         "error: cannot compare a.yaml (kind FilledSkill) with library.yaml (kind SkillLibrary): "
         "a diff needs two artifacts of one kind\n"),
        (["empty.yaml", "empty.yaml"],
         "error: empty.yaml: empty file; an artifact has apiVersion, kind and a body\n"),
        (["a.yaml", "missing.yaml"], "error: missing.yaml: file does not exist\n"),
    ],
)
def test_diff_refuses_other_kinds_and_empty_files(
    files: Path, args: list[str], message: str
) -> None:
    result = runner.invoke(app, ["diff", *args])
    assert result.exit_code == 1
    assert result.stderr == message
    assert result.stdout == ""


def test_fill_refuses_to_overwrite_an_invalid_artifact_unless_refill(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    first = runner.invoke(app, ["fill", "Grasp", "black cup", "--out", "filled", "--json"])
    assert first.exit_code == 0, first.output
    path = Path(yaml.safe_load(first.stdout)["path"])
    document = yaml.safe_load(path.read_text())
    document["spec"]["template"]["stages"]["grasp"]["tolerance"] = "sloppy"
    edited = yaml.safe_dump(document)
    path.write_text(edited)
    refused = runner.invoke(app, ["fill", "Grasp", "black cup", "--out", "filled"])
    assert refused.exit_code == 1
    assert refused.stderr == (
        f"error: {path}: not a valid FilledSkill:\n"
        "  spec.template.stages.grasp.tolerance: 'precise' was expected\n"
        f"{path} was not overwritten: fix it, or fill it again with msf fill --refill\n"
    )
    assert path.read_text() == edited
    refilled = runner.invoke(app, ["fill", "Grasp", "black cup", "--out", "filled", "--refill"])
    assert refilled.exit_code == 0, refilled.output
    assert refilled.stdout == f"{path} (cache miss, 0 tokens)\n"
    assert "sloppy" not in path.read_text()


@pytest.mark.parametrize(("args", "message"), [
    (["fill", "Pick", "lego"],
     "error: 'Pick' is a meta skill; a fill is of one atomic skill (Grasp, MoveTo, Press, "
     "Release, Rotate), in a meta skill's context with --in; msf plan \"INSTRUCTION\" --fill "
     "fills every step of an instruction\n"),
    (["fill", "Grasp", "lego", "--in", "Pur"],
     "error: unknown meta skill 'Pur' (did you mean 'Pour'?); known: Fold, Pick, Place, Pour, "
     "PutDown, Stack, Unscrew\n"),
])
def test_fill_says_what_a_meta_skill_is_and_what_was_meant(files: Path, args: list[str],
                                                           message: str) -> None:
    result = runner.invoke(app, [*args, "--out", "filled"])
    assert (result.exit_code, result.stderr) == (1, message)


def test_fill_warns_of_an_object_nothing_describes(files: Path) -> None:
    unknown = runner.invoke(app, ["fill", "Grasp", "flying saucer", "--out", "filled"])
    assert unknown.exit_code == 0
    assert unknown.stderr == (
        "warning: nothing tells what 'flying saucer' is (no object-family word in its name, no "
        "--kappa): it was described as a generic object; give --kappa shape=...,size=... to "
        "say\n")
    known = runner.invoke(app, ["fill", "Grasp", "red cup", "--out", "filled"])
    assert (known.exit_code, known.stderr) == (0, "")


def test_a_target_point_is_described_by_the_target(files: Path) -> None:
    result = runner.invoke(app, ["fill", "MoveTo", "red lego", "--target", "black cup",
                                 "--in", "Place", "--out", "filled"])
    assert result.exit_code == 0, result.output
    artifact = yaml.safe_load(Path(result.stdout.split(" (cache")[0]).read_text())
    point = artifact["spec"]["contract"]["keypoints"]["target_point"]["description"]
    assert point == "the centre of the black cup's opening"
