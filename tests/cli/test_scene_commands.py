"""`msf scene list` and `msf scene show` through typer's CliRunner."""

import json
from pathlib import Path

from typer.testing import CliRunner

from maniskill.cli.scene_commands import scene_app

runner = CliRunner()


def test_list_json() -> None:
    result = runner.invoke(scene_app, ["list", "--json"])
    assert result.exit_code == 0, result.output
    scenes = {s["name"]: s for s in json.loads(result.stdout)["scenes"]}
    assert len(scenes) == 16
    objects = {o["id"]: o for o in scenes["tabletop"]["objects"]}
    assert objects["red_lego"]["group"] == "lego"
    assert objects["brown_box"]["fixed"] is True


def test_list_text() -> None:
    result = runner.invoke(scene_app, ["list"])
    assert result.exit_code == 0
    assert "tabletop: the paper's planner example" in result.stdout
    assert "  objects: red_lego, black_cup, brown_box, blue_bowl, penguin, yellow_pencil" \
        in result.stdout


def test_show_writes_a_png(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    result = runner.invoke(scene_app, ["show", "tabletop", "--seed", "3", "--out", str(out),
                                       "--width", "160", "--height", "120", "--settle", "0.1"])
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert result.stdout.startswith(f"wrote {out} (160x120, scene tabletop, seed 3")


def test_show_unknown_scene(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    result = runner.invoke(scene_app, ["show", "tabeltop", "--out", str(out)])
    assert result.exit_code == 1
    assert result.stderr.startswith("error: unknown scene 'tabeltop'; known: ")
    assert not out.exists()


def test_show_bad_scene_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("apiVersion: maniskill/v1\nkind: Scene\ndescription: bad\n"
                    "objects:\n  - object: unicorn\n")
    result = runner.invoke(scene_app, ["show", str(path), "--out", str(tmp_path / "x.png")])
    assert result.exit_code == 1
    assert result.stderr.startswith(f"error: {path}: field 'objects[0].object': unknown "
                                    f"object 'unicorn'; known: allen_key, ")


def test_show_unknown_view(tmp_path: Path) -> None:
    result = runner.invoke(scene_app, ["show", "tabletop", "--view", "top",
                                       "--out", str(tmp_path / "x.png")])
    assert result.exit_code == 1
    assert result.stderr == "error: unknown view 'top'; known: close, overview\n"
