"""The paper's suites as tasks: every instruction plans, bad files are clear errors."""

from pathlib import Path

import pytest

from maniskill.dsl.loader import load_library
from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.exceptions import SuiteError
from maniskill.plan.planner import Planner
from maniskill.resources import data_dir


def test_the_paper_suites_and_their_sizes() -> None:
    tasks = load_suite_tasks()
    by_suite: dict[str, int] = {}
    for task in tasks:
        by_suite[task.suite] = by_suite.get(task.suite, 0) + 1
    assert by_suite == {"instance_transfer": 30, "functional": 4, "long_horizon": 3}


def test_every_instruction_plans() -> None:
    planner = Planner(load_library([data_dir("skills"), data_dir("contracts")]).library)
    calls = {
        t.task: [c.skill for c in planner.plan(t.instruction).calls] for t in load_suite_tasks()
    }
    assert calls["task_c"] == ["Pick", "Place"] * 3 + ["Pour", "Pick", "Place"]
    assert calls["six_objects"] == ["Pick", "Place"] * 6
    assert calls["stack_cones"] == ["Stack", "Stack"]
    assert calls["unscrew"] == ["Unscrew"]
    assert calls["penguin"] == ["Pick", "Place"]


def test_every_scene_named_exists() -> None:
    scenes = {p.stem for p in (data_dir("examples") / "scenes").glob("*.yaml")}
    missing = {t.scene for t in load_suite_tasks()} - scenes
    assert missing <= {
        "functional_unscrew",
        "functional_pour",
        "functional_press",
        "functional_fold",
    }


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("suites: 3\n", "expected a mapping 'suites: {name: [tasks]}'"),
        ("suites:\n  a:\n    - {task: t, scene: s}\n", "suites.a[0]: missing instruction"),
        (
            "suites:\n  a:\n    - {task: t, scene: s, instruction: i}\n"
            "    - {task: t, scene: s, instruction: j}\n",
            "suites.a[1]: task 't' appears twice in a",
        ),
    ],
)
def test_bad_suite_files(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "suites.yaml"
    path.write_text(text)
    with pytest.raises(SuiteError) as caught:
        load_suite_tasks(path)
    assert str(caught.value) == f"{path}: {message}"


def test_every_suite_instruction_is_a_task_of_its_scene_with_a_success_test() -> None:
    from maniskill.sim.objects.object_library import load_object_library
    from maniskill.sim.scene_spec import find_scene, load_scene_spec

    library = load_object_library()
    for task in load_suite_tasks():
        spec = load_scene_spec(find_scene(task.scene), library)
        assert task.instruction in spec.tasks, (task.scene, task.instruction)
        assert task.instruction in {s.task for s in spec.success}, (task.scene, task.instruction)
