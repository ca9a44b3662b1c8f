"""The predicate registry and the scene files' `success:` sections: every shipped task has a
predicate; bad entries name the file, the field and the valid choices."""

from pathlib import Path

import pytest

from maniskill.sim.scene_errors import SceneFileError
from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names
from maniskill.sim.success import (
    PREDICATES,
    CapTurned,
    EdgeFolded,
    InTarget,
    Sequence,
    SuccessResult,
    UnknownPredicateError,
    predicate_kind,
)

GOOD = """apiVersion: maniskill/v1
kind: Scene
description: a test scene
tasks:
  - press the push button
  - put the red lego in the cup
objects:
  - object: push_button
  - object: red_lego
  - object: black_cup
success:
  - task: press the push button
    predicate: button_pressed
    object: push_button
"""


def _scene(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


def test_every_shipped_task_has_a_success_predicate() -> None:
    for name in scene_names():
        spec = load_scene_spec(find_scene(name))
        assert [s.task for s in spec.success] == list(spec.tasks), name


def test_the_suites_name_their_predicates() -> None:
    unscrew = load_scene_spec(find_scene("functional_unscrew")).success[0].predicate
    assert unscrew == CapTurned("screw_bottle")
    fold = load_scene_spec(find_scene("functional_fold")).success[0].predicate
    assert fold == EdgeFolded("fold_towel", "any")
    task_c = load_scene_spec(find_scene("long_horizon_task_c")).success[0].predicate
    assert isinstance(task_c, Sequence) and len(task_c.steps) == 6
    assert task_c.steps[0] == InTarget("yellow_lego", "black_cup")


def test_the_registry() -> None:
    assert set(PREDICATES) == {"in_target", "cap_turned", "button_pressed", "beads_in_target",
                               "edge_folded", "cone_stacked", "sequence"}
    assert predicate_kind("cap_turned").fields == ("object",)
    with pytest.raises(UnknownPredicateError, match=r"^unknown success predicate 'cap_turnd'; "
                       r"known: beads_in_target, button_pressed, cap_turned, cone_stacked, "
                       r"edge_folded, in_target, sequence$"):
        predicate_kind("cap_turnd")


def test_a_result_prints_its_measurement() -> None:
    result = SuccessResult("cap_turned", True, 121.0, 90.0, "deg", ">=", "the cap turned")
    assert str(result) == "cap_turned passed: 121 deg (needs >= 90 deg); the cap turned"


@pytest.mark.parametrize(("old", "new", "message"), [
    ("predicate: button_pressed", "predicate: button_press",
     "field 'success[0].predicate': unknown success predicate 'button_press'; known: "
     "beads_in_target, button_pressed, cap_turned, cone_stacked, edge_folded, in_target, "
     "sequence"),
    ("    object: push_button\n", "    object: red_lego\n",
     "field 'success[0].object': 'red_lego' is not a push button; a push button here: "
     "push_button"),
    ("    object: push_button\n", "    object: push_buton\n",
     "field 'success[0].object': 'push_buton' is not one of: black_cup, push_button, red_lego"),
    ("  - task: press the push button\n", "  - task: press the button\n",
     "field 'success[0].task': 'press the button' is not one of: press the push button, put "
     "the red lego in the cup"),
    ("    object: push_button\n", "    object: push_button\n    depth: 0.01\n",
     "field 'success[0].depth': unknown field; allowed here: object, predicate, task"),
    ("    object: push_button\n", "    object: push_button\n"
     "  - {task: put the red lego in the cup, predicate: in_target, object: red_lego,"
     " target: red_lego}\n",
     "field 'success[1].target': 'red_lego' is not a container; a container here: black_cup"),
    ("    object: push_button\n", "    object: push_button\n"
     "  - {task: put the red lego in the cup, predicate: sequence, steps: [{predicate: "
     "cone_stacked, object: red_lego, target: black_cup}]}\n",
     "field 'success[1].steps[0].object': 'red_lego' is not a cone; a cone here: none"),
    ("    object: push_button\n", "    object: push_button\n"
     "  - {task: press the push button, predicate: button_pressed, object: push_button}\n",
     "field 'success[1].task': this task already has a success predicate"),
])
def test_bad_success_entries(tmp_path: Path, old: str, new: str, message: str) -> None:
    assert old in GOOD
    path = _scene(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(SceneFileError) as caught:
        load_scene_spec(path)
    assert str(caught.value) == f"{path}: {message}"
