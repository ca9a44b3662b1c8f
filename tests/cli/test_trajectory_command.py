"""`msf trajectory`: a grounded program compiled to trajectory files, and its exit codes."""

import json
from pathlib import Path
from typing import Any

import yaml
from typer.testing import CliRunner

from maniskill.cli.app import app
from maniskill.compile.trajectory_io import read_trajectory

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "grounded" / "pick_red_lego.yaml"
runner = CliRunner()


def test_compiles_every_step_to_files(tmp_path: Path) -> None:
    result = runner.invoke(app, ["trajectory", str(EXAMPLE), "--out", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert [(s["skill"], s["arm"]) for s in data["steps"]] == [
        ("Grasp", "left"),
        ("MoveTo", "left"),
        ("MoveTo", "left"),
        ("Release", "left"),
    ]
    assert data["duration_s"] == round(sum(s["duration_s"] for s in data["steps"]), 4)
    first = read_trajectory(Path(data["steps"][0]["summary"]))
    assert first.duration == data["steps"][0]["duration_s"]
    assert [e.action for e in first.gripper_events] == ["open", "close"]


def test_a_bad_file_is_exit_1(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("kind: Nothing\n")
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 1
    assert result.stderr == f"error: {path}: not a maniskill/v1 GroundedProgram document\n"
    assert not (tmp_path / "out").exists()


def test_an_unreachable_step_is_exit_2(tmp_path: Path) -> None:
    document = _with_absolute_artifacts()
    for step in document["steps"]:
        for keypoint in step["keypoints"]:
            keypoint["position"][0] += 0.6  # 60 cm farther than any arm reaches
    path = tmp_path / "far.yaml"
    path.write_text(yaml.safe_dump(document))
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert result.stderr.startswith(
        "error: step 0 (Grasp) failed: no free arm can do it on red lego"
    )


def _with_absolute_artifacts() -> dict[str, Any]:
    """The example as data, its artifacts by absolute path (to be written elsewhere)."""
    document: dict[str, Any] = yaml.safe_load(EXAMPLE.read_text())
    for step in document["steps"]:
        step["artifact"] = str((EXAMPLE.parent / step["artifact"]).resolve())
    return document


def test_a_template_input_error_is_exit_1_and_said_once(tmp_path: Path) -> None:
    # Bad input to a step (a keypoint the template needs is not grounded) is not "no free
    # arm" (exit 2): it passes through arm choice with its own message and exit code 1.
    document = _with_absolute_artifacts()
    document["steps"][0]["keypoints"][0]["label"] = "elsewhere"
    path = tmp_path / "unlabelled.yaml"
    path.write_text(yaml.safe_dump(document))
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 1
    assert result.stderr == (
        "error: step 0 (Grasp) has no grounded keypoint 'grasp_left'; grounded: elsewhere, "
        "grasp_right\n"
    )
    assert not (tmp_path / "out").exists()


def test_a_non_utf8_artifact_is_named_not_a_traceback(tmp_path: Path) -> None:
    document = _with_absolute_artifacts()
    artifact = tmp_path / "latin1.yaml"
    artifact.write_bytes(Path(document["steps"][0]["artifact"]).read_bytes() + b"# caf\xe9\n")
    document["steps"][0]["artifact"] = str(artifact)
    path = tmp_path / "grounded.yaml"
    path.write_text(yaml.safe_dump(document))
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 1
    lines = artifact.read_bytes().count(b"\n")
    assert result.stderr == (
        f"error: {path}: field 'steps[0].artifact': {artifact}: invalid UTF-8 byte 0xe9 at "
        f"line {lines}, column 6; YAML files must be UTF-8\n"
    )


def test_a_key_twice_in_a_grounded_program_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "twice.yaml"
    path.write_text(EXAMPLE.read_text().replace("holding: {}\n", "holding: {}\nholding: {}\n"))
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 1
    assert result.stderr == (
        f"error: {path}: not valid YAML at line 6, column 1: key 'holding' appears twice in a "
        "mapping (first at line 5)\n"
    )


def test_a_3_mb_grounded_program_is_refused_unread(tmp_path: Path) -> None:
    path = tmp_path / "huge.yaml"
    path.write_text(EXAMPLE.read_text() + "#" * 3_000_000 + "\n")
    size = path.stat().st_size
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 1
    assert result.stderr == (
        f"error: {path}: file is {size:,} bytes; YAML files are limited to 1,000,000 bytes "
        "and this one was not read\n"
    )
