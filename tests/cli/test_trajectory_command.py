"""`msf trajectory`: a grounded program compiled to trajectory files, and its exit codes."""

import json
from pathlib import Path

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
    document = yaml.safe_load(EXAMPLE.read_text())
    for step in document["steps"]:
        step["artifact"] = str((EXAMPLE.parent / step["artifact"]).resolve())
        for keypoint in step["keypoints"]:
            keypoint["position"][0] += 0.6  # 60 cm farther than any arm reaches
    path = tmp_path / "far.yaml"
    path.write_text(yaml.safe_dump(document))
    result = runner.invoke(app, ["trajectory", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert result.stderr.startswith(
        "error: step 0 (Grasp) failed: no free arm can do it on red lego"
    )
