"""Every goal is reachable at all: each pick-and-place goal of the suites, set by hand
(the objects placed in their target and let settle), passes the scene's own success
predicate, before any robot is measured (issue #14).

A hand-placed goal must be a state the physics keeps: nothing is set into anything else,
and nothing is pushed up out of where it was put (an object wedged on the rims of a box
too small for it fails here, whatever the predicate says).
"""

import copy
import dataclasses
import functools
import math

import mujoco
import numpy as np
import pytest

from maniskill.eval.suite_tasks import SuiteTask, load_suite_tasks
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec
from maniskill.sim.success import InTarget, Sequence, SuccessPredicate, SuccessProgress
from maniskill.sim.success.world_state import centre_of_mass
from tests.sim.goal_helpers import Slot, long_side_slot, pack, place_at, place_in

#: Seconds the world runs after the objects are set, so that they settle.
SETTLE = 1.5
#: Deepest allowed overlap [m] of a set object with anything, right after it is set.
OVERLAP = 0.002
#: Highest allowed rise [m] of a set object's centre of mass while it settles.
RISE = 0.004
#: Cones are let go this far [m] above the lower cone's base, higher than they nest.
CONE_LIFT = 0.03


@functools.cache
def _settled(scene: str) -> BuiltScene:
    built = build_scene(load_scene_spec(find_scene(scene)), seed=0)
    built.settle(0.3)
    return built


def fresh(scene: str) -> BuiltScene:
    """Scene `scene` (seed 0) as it rests on the table, a copy of its state for one case."""
    built = _settled(scene)
    return dataclasses.replace(built, data=copy.copy(built.data))


def predicate_of(scene: BuiltScene, task: SuiteTask) -> SuccessPredicate:
    """The scene's success predicate of `task`."""
    return {s.task: s.predicate for s in scene.spec.success}[task.instruction]


def overlaps(scene: BuiltScene, idents: tuple[str, ...]) -> list[str]:
    """The contacts deeper than `OVERLAP` that involve objects `idents` (geom or flex
    names and depth [mm])."""
    mine = {scene.instance(i).index for i in idents}
    body_instance = scene.body_instances()
    found = []
    for contact in scene.data.contact[:scene.data.ncon]:
        if contact.dist >= -OVERLAP:
            continue
        names, owners = [], []
        for k in (0, 1):
            if contact.geom[k] >= 0:
                names.append(scene.model.geom(contact.geom[k]).name)
                owners.append(int(body_instance[scene.model.geom_bodyid[contact.geom[k]]]))
            else:
                flex = int(contact.flex[k])
                names.append(mujoco.mj_id2name(scene.model, mujoco.mjtObj.mjOBJ_FLEX, flex))
                owners.append(scene.instance(names[-1]).index)
        if mine & set(owners):
            found.append(f"{names[0]} / {names[1]} {contact.dist * 1000:.1f} mm")
    return found


def settle_and_check(scene: BuiltScene, idents: tuple[str, ...]) -> None:
    """Asserts that the set objects overlap nothing, then runs `SETTLE` seconds and asserts
    that none of them rose (it was kept where it was put)."""
    mujoco.mj_forward(scene.model, scene.data)
    found = overlaps(scene, idents)
    assert not found, f"set into something ({len(found)} contacts): {', '.join(found[:3])}"
    before = {i: centre_of_mass(scene, scene.instance(i).bodies) for i in idents}
    scene.settle(SETTLE)
    for ident in idents:
        rise = centre_of_mass(scene, scene.instance(ident).bodies)[2] - before[ident][2]
        assert rise <= RISE, f"'{ident}' rose {rise * 1000:.1f} mm: it does not fit"


def place_all(scene: BuiltScene, idents: tuple[str, ...], target: str,
              pile: bool = False) -> None:
    """Sets `idents` side by side on `target`'s floor (one alone: centred, along; see
    `pack` for `pile`)."""
    slots = (pack(scene, idents, target, pile) if len(idents) > 1
             else (long_side_slot(scene, idents[0], target),))
    for slot in slots:
        place_in(scene, slot, target)


def _tasks(suite: str) -> list[SuiteTask]:
    return [t for t in load_suite_tasks() if t.suite == suite]


@pytest.mark.parametrize("task", _tasks("instance_transfer"), ids=lambda t: t.task)
def test_each_instance_rests_in_the_box(task: SuiteTask) -> None:
    scene = fresh(task.scene)
    predicate = predicate_of(scene, task)
    assert isinstance(predicate, InTarget)
    place_all(scene, (predicate.object,), predicate.target)
    settle_and_check(scene, (predicate.object,))
    result = predicate.evaluate(scene)
    assert result.passed, f"{task.task}: '{predicate.object}' in '{predicate.target}': {result}"


def _long(task: str) -> SuiteTask:
    return next(t for t in _tasks("long_horizon") if t.task == task)


def test_six_objects_packed_side_by_side_in_the_box_all_count() -> None:
    task = _long("six_objects")
    scene = fresh(task.scene)
    predicate = predicate_of(scene, task)
    assert isinstance(predicate, Sequence)
    steps = [s for s in predicate.steps if isinstance(s, InTarget)]
    objects = tuple(s.object for s in steps)
    assert len(objects) == 6 and {s.target for s in steps} == {"brown_box"}
    place_all(scene, objects, "brown_box")
    settle_and_check(scene, objects)
    result = predicate.evaluate(scene)
    assert result.passed, f"six_objects: {result}"


def _stack(scene: BuiltScene, upper: str, lower: str) -> None:
    i = scene.model.body(lower).id
    origin, rotation = scene.data.xpos[i], scene.data.xmat[i].reshape(3, 3)
    place_at(scene, upper, origin + rotation[:, 2] * CONE_LIFT, rotation)


def test_the_cones_stacked_by_hand_count() -> None:
    task = _long("stack_cones")
    scene = fresh(task.scene)
    predicate = predicate_of(scene, task)
    progress = SuccessProgress.start(predicate)
    _stack(scene, "blue_cone", "orange_cone")
    settle_and_check(scene, ("blue_cone",))
    _stack(scene, "yellow_cone", "blue_cone")
    settle_and_check(scene, ("yellow_cone",))
    result = progress.advance(scene).result()
    assert result.passed, f"stack_cones: {result}"


def test_task_c_goals_in_turn_count() -> None:
    task = _long("task_c")
    scene = fresh(task.scene)
    progress = SuccessProgress.start(predicate_of(scene, task))
    # The 9 cm cup cannot take the two Duplo-scale bricks side by side: they pile up.
    place_all(scene, ("yellow_lego", "blue_lego"), "black_cup", pile=True)
    place_all(scene, ("red_lego",), "red_bowl")
    settle_and_check(scene, ("yellow_lego", "blue_lego", "red_lego"))
    progress = progress.advance(scene)
    assert progress.done == 3, f"task_c, the cup and the bowl: {progress.result()}"
    # The pour leaves the bricks in the box; the bowl, the red brick in it, goes in too.
    place_all(scene, ("yellow_lego", "blue_lego", "red_bowl"), "brown_box")
    place_in(scene, Slot("red_lego", 0.0, 0.0, 0.0), "red_bowl")
    settle_and_check(scene, ("yellow_lego", "blue_lego", "red_bowl", "red_lego"))
    result = progress.advance(scene).result()
    assert result.passed, f"task_c, the box: {result}"
    assert math.isclose(result.measured, 6.0)
    assert np.isfinite(scene.data.qpos).all()
