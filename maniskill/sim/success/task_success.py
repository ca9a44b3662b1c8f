"""A scene's `success:` section: which predicate decides each of its tasks."""

from dataclasses import dataclass

from maniskill.sim.scene_yaml import SceneYaml
from maniskill.sim.success.success_predicate import SuccessPredicate
from maniskill.sim.success.success_registry import SceneObjects, read_predicate


@dataclass(frozen=True)
class TaskSuccess:
    """The goal test `predicate` of the scene's task `task` (its instruction)."""

    task: str
    predicate: SuccessPredicate


def read_task_success(node: SceneYaml, tasks: tuple[str, ...],
                      objects: SceneObjects) -> tuple[TaskSuccess, ...]:
    """The entries of a `success:` list: `{task: INSTRUCTION, predicate: NAME, ...}`.

    Raises:
        SceneFileError: a task that is not one of `tasks` or is given twice, or a bad
            predicate (see `read_predicate`).
    """
    result: list[TaskSuccess] = []
    for entry in node.sequence():
        task = entry["task"].choice(tasks)
        if any(done.task == task for done in result):
            raise entry["task"].fail("this task already has a success predicate")
        result.append(TaskSuccess(task, read_predicate(entry, objects, extra=("task",))))
    return tuple(result)
