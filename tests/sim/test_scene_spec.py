"""Scene files: the shipped ones load; every kind of bad input names file, field, choices."""

from pathlib import Path

import pytest

from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_errors import SceneError, SceneFileError, UnknownSceneError
from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names

GOOD = """apiVersion: maniskill/v1
kind: Scene
description: a test scene
objects:
  - object: red_lego
    position: [0.40, 0.10]
  - object: black_cup
    position: [0.45, -0.15]
"""


def test_the_shipped_scenes() -> None:
    names = scene_names()
    assert "tabletop" in names and "long_horizon_task_c" in names
    assert sum(n.startswith("pick_place_") for n in names) == 8
    tabletop = load_scene_spec(find_scene("tabletop"))
    assert {"red_lego", "black_cup", "brown_box"} <= set(tabletop.ids)
    task_c = load_scene_spec(find_scene("long_horizon_task_c"))
    assert set(task_c.ids) == {"yellow_lego", "blue_lego", "red_lego", "black_cup",
                               "red_bowl", "brown_box"}


def _scene(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


def test_a_good_file_builds(tmp_path: Path) -> None:
    scene = build_scene(load_scene_spec(_scene(tmp_path, GOOD)))
    assert scene.layout.pose("red_lego").x == 0.40


@pytest.mark.parametrize(("old", "new", "message"), [
    ("object: red_lego", "object: red_leggo",
     "field 'objects[0].object': unknown object 'red_leggo'; known: allen_key, bead_cup, "
     "black_cup, black_pen, black_usb_cable, blue_bowl, blue_cone, blue_lego, blue_marker, "
     "blue_towel, blue_water_bottle, brown_box, fold_towel, green_bottle, green_bowl, "
     "grey_elephant, large_brown_box, lego_tower, orange_cone, penguin, push_button, "
     "red_bowl, red_lego, red_paper_cup, red_rope, red_screwdriver, rubber_duck, "
     "screw_bottle, teddy_bear, white_bowl, white_mug, wrench, yellow_cone, yellow_lego, "
     "yellow_pencil, yellow_screwdriver"),
    ("description: a test scene\n", "",
     "field 'description': missing (present here: apiVersion, kind, objects)"),
    ("  - object: black_cup\n", "  - id: cup\n",
     "field 'objects[1].object': missing (present here: id, position)"),
    ("kind: Scene", "kind: Sceen", "field 'kind': 'Sceen' is not one of: Scene"),
    ("    position: [0.40, 0.10]", "    place: [0.40, 0.10]",
     "field 'objects[0].place': unknown field; allowed here: id, object, position, yaw"),
    ("object: black_cup", "object: red_lego",
     "field 'objects[1].id': 'red_lego' is already the id of objects[0]; give each copy "
     "its own id"),
])
def test_bad_scene_files(tmp_path: Path, old: str, new: str, message: str) -> None:
    path = _scene(tmp_path, GOOD.replace(old, new))
    with pytest.raises(SceneFileError) as caught:
        load_scene_spec(path)
    assert str(caught.value) == f"{path}: {message}"


@pytest.mark.parametrize(("old", "new", "message"), [
    ("[0.45, -0.15]", "[0.80, 0.0]",
     "field 'objects[1].position': (0.800, 0.000) m is not a reachable placement: valid "
     "positions lie in x 0.24..0.62 m, y -0.50..0.50 m in base_link"),
    ("[0.45, -0.15]", "[0.42, 0.12]",
     "field 'objects[1].position': 'black_cup' at (0.420, 0.120) m overlaps 'red_lego' at "
     "(0.400, 0.100) m; move one (footprints need a 1 cm gap)"),
])
def test_bad_placements(tmp_path: Path, old: str, new: str, message: str) -> None:
    path = _scene(tmp_path, GOOD.replace(old, new))
    with pytest.raises(SceneFileError) as caught:
        build_scene(load_scene_spec(path))
    assert str(caught.value) == f"{path}: {message}"
    assert isinstance(caught.value, SceneError)


def test_unknown_scene_lists_the_known_ones() -> None:
    with pytest.raises(UnknownSceneError, match=r"^unknown scene 'tabeltop'; known: "
                                                r"functional_fold, .*tabletop$"):
        find_scene("tabeltop")
