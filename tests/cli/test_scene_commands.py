"""`msf scene list` and `msf scene show` through typer's CliRunner."""

import json
from pathlib import Path

from typer.testing import CliRunner, Result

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


def test_list_text_shows_each_object_with_its_library_object_and_group() -> None:
    result = runner.invoke(scene_app, ["list"])
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    start = lines.index("tabletop: the paper's planner example (red lego, black cup, brown box) "
                        "with distractors")
    assert lines[start + 1:start + 7] == [
        "  red_lego       object red_lego, group lego, fixed",
        "  black_cup      object black_cup, group bottle_cup, fixed",
        "  brown_box      object brown_box, group container, fixed",
        "  blue_bowl      object blue_bowl, group bowl",
        "  penguin        object penguin, group toy",
        "  yellow_pencil  object yellow_pencil, group pen",
    ]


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


def _show_file(path: Path, text: str) -> Result:
    """`msf scene show` of a scene file at `path`: the Scene head, then `text`."""
    path.write_text("apiVersion: maniskill/v1\nkind: Scene\n" + text)
    return runner.invoke(scene_app, ["show", str(path), "--out", str(path.with_suffix(".png"))])


def test_show_bad_scene_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    result = _show_file(path, "description: bad\nobjects:\n  - object: unicorn\n")
    assert result.exit_code == 1
    assert result.stderr.startswith(f"error: {path}: field 'objects[0].object': unknown "
                                    f"object 'unicorn'; known: allen_key, ")


def test_show_unknown_view(tmp_path: Path) -> None:
    result = runner.invoke(scene_app, ["show", "tabletop", "--view", "top",
                                       "--out", str(tmp_path / "x.png")])
    assert result.exit_code == 1
    assert result.stderr == "error: unknown view 'top'; known: close, overview\n"


def test_show_refuses_another_suffix_than_png(tmp_path: Path) -> None:
    out = tmp_path / "scene.jpg"
    result = runner.invoke(scene_app, ["show", "tabletop", "--out", str(out)])
    assert result.exit_code == 1
    assert result.stderr == f"error: --out {out}: not a .png file; it is written as PNG\n"
    assert not out.exists()


def test_show_refuses_a_missing_folder(tmp_path: Path) -> None:
    out = tmp_path / "nowhere" / "scene.png"
    result = runner.invoke(scene_app, ["show", "tabletop", "--out", str(out)])
    assert result.exit_code == 1
    assert result.stderr == f"error: --out {out}: folder '{out.parent}' does not exist\n"
    assert not out.parent.exists()


def test_show_names_the_out_file_not_a_temporary(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    out.mkdir()  # a folder where the picture should go
    result = runner.invoke(scene_app, ["show", "tabletop", "--out", str(out), "--width", "32",
                                       "--height", "32", "--settle", "0"])
    assert result.exit_code == 1
    assert result.stderr == f"error: {out}: Is a directory\n"
    assert [p.name for p in tmp_path.iterdir()] == ["scene.png"]


def test_show_refuses_a_scene_file_with_a_key_twice(tmp_path: Path) -> None:
    path = tmp_path / "twice.yaml"
    result = _show_file(path, "description: one\ndescription: two\nobjects: []\n")
    assert result.exit_code == 1
    assert result.stderr == (f"error: {path}: not valid YAML at line 4, column 1: key "
                             "'description' appears twice in a mapping (first at line 3)\n")


def test_show_says_plainly_that_a_scene_file_does_not_exist(tmp_path: Path) -> None:
    path = tmp_path / "gone.yaml"
    result = runner.invoke(scene_app, ["show", str(path), "--out", str(tmp_path / "x.png")])
    assert result.exit_code == 1
    assert result.stderr == f"error: {path}: file does not exist\n"
