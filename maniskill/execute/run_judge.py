"""Which success predicate judges a run in simulation, found from its plan.

A scene's task is found by its plan, not its wording: the instruction's calls, with their
objects resolved to scene ids, are compared with each listed task's, so a paraphrase is
judged by that task's predicate. An instruction no listed task matches gets a predicate
derived from its calls' effects, in sequence, and labelled `derived`:
Place/Stack(x, y) → x in y (on y, for cones); Press(x) → pressed; Unscrew(x) → turned;
Pour(x, y) → the beads, or whatever the plan put into x, in y; Fold(x) → an edge folded.
On a real robot only the post-conditions judge.
"""

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from maniskill.exceptions import ManiskillError
from maniskill.execute.object_names import SceneObjects
from maniskill.plan.program import Program, SkillCall
from maniskill.sim.objects.fixture_spec import BeadsSpec, PushButtonSpec, ScrewCapSpec
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.scene_spec import SceneSpec
from maniskill.sim.success.beads_in_target_predicate import BeadsInTarget
from maniskill.sim.success.button_pressed_predicate import ButtonPressed
from maniskill.sim.success.cap_turned_predicate import CapTurned
from maniskill.sim.success.cone_stacked_predicate import ConeStacked
from maniskill.sim.success.container_hollow import hollow_of
from maniskill.sim.success.edge_folded_predicate import EdgeFolded
from maniskill.sim.success.in_target_predicate import InTarget
from maniskill.sim.success.sequence_predicate import Sequence
from maniskill.sim.success.success_predicate import SuccessPredicate

Signature = tuple[tuple[str, str | None, str | None], ...]


@dataclass(frozen=True)
class TaskJudge:
    """The predicate that judges the run (None: nothing to judge by), where it came from
    (`task` or `derived`) and the scene task it belongs to."""

    predicate: SuccessPredicate | None
    source: str
    task: str | None = None

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        name = None if self.predicate is None else self.predicate.name
        return {"predicate": name, "source": self.source, "task": self.task}


def signature(calls: tuple[SkillCall, ...], names: Mapping[str, str]) -> Signature:
    """The calls with their objects as scene ids (`names`: planner name → id)."""
    return tuple((c.skill, names.get(c.held or "", c.held), names.get(c.target or "", c.target))
                 for c in calls)


def resolve_calls(calls: tuple[SkillCall, ...], objects: SceneObjects) -> dict[str, str]:
    """Every object name of `calls` → its scene id.

    Raises:
        ObjectNameError: a name the scene lacks or cannot tell apart.
    """
    names = [n for c in calls for n in (c.held, c.target) if n is not None]
    return {name: objects.resolve(name) for name in names}


def _is_cone(spec: ObjectSpec) -> bool:
    return spec.kappa.shape == "conical"


def _placed(x: str, y: str, objects: Mapping[str, ObjectSpec]) -> SuccessPredicate | None:
    if _is_cone(objects[x]) and _is_cone(objects[y]):
        return ConeStacked(x, y)
    return InTarget(x, y) if hollow_of(objects[y]) is not None else None


def derived_predicate(sig: Signature, objects: Mapping[str, ObjectSpec]
                      ) -> SuccessPredicate | None:
    """The predicate of the calls' effects in sequence (None: no call has a listed one)."""
    steps: list[SuccessPredicate] = []
    inside: dict[str, list[str]] = {}  # container → what the plan put into it
    for skill, held, target in sig:
        step: SuccessPredicate | None = None
        spec = objects.get(held or "")
        if skill in ("Place", "Stack") and held and target:
            step = _placed(held, target, objects)
            inside.setdefault(target, []).append(held)
        elif skill == "Press" and (target or held):
            ident = target or held
            assert ident is not None
            if isinstance(objects[ident].fixture, PushButtonSpec):
                step = ButtonPressed(ident)
        elif skill == "Unscrew" and held and spec and isinstance(spec.fixture, ScrewCapSpec):
            step = CapTurned(held)
        elif skill == "Fold" and held and spec and spec.body == "cloth":
            step = EdgeFolded(held, "any")
        elif skill == "Pour" and held and target and spec:
            if isinstance(spec.fixture, BeadsSpec):
                step = BeadsInTarget(held, target)
            elif inside.get(held):
                steps.extend(InTarget(c, target) for c in inside[held])
        if step is not None:
            steps.append(step)
    if not steps:
        return None
    return steps[0] if len(steps) == 1 else Sequence(tuple(steps))


def judge_for(program: Program, names: Mapping[str, str], spec: SceneSpec,
              objects: SceneObjects, plan: Callable[[str], Program]) -> TaskJudge:
    """The judge of `program` in scene `spec` (see the module docstring)."""
    wanted = signature(program.calls, names)
    for entry in spec.success:
        try:
            calls = plan(entry.task).calls
            theirs = signature(calls, resolve_calls(calls, objects))
        except ManiskillError:
            continue  # a task the planner or the scene cannot read is no match
        if theirs == wanted:
            return TaskJudge(entry.predicate, "task", entry.task)
    predicate = derived_predicate(wanted, objects.objects)
    return TaskJudge(predicate, "derived" if predicate is not None else "none")
