"""Every library object loads and comes to rest on the table; concave ones hold things."""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import ObjectPlacement, SceneSpec
from tests.sim.scene_helpers import body_speeds, single_object_scene

TABLE = 0.75


@pytest.mark.parametrize("name", load_object_library().names)
def test_object_rests_on_the_table(name: str) -> None:
    scene = single_object_scene(name)
    bodies = scene.instances[0].bodies
    ids = [scene.model.body(b).id for b in bodies]
    start = scene.data.xpos[ids].copy()
    scene.settle(1.0)
    moved = np.abs(scene.data.xpos[ids] - start).max()
    assert moved < 0.006, f"{name} moved {moved:.4f} m"
    assert body_speeds(scene, bodies).max() < 0.02
    assert scene.data.xpos[ids][:, 2].min() > TABLE - 0.002


def _free_joint_address(scene: BuiltScene, name: str) -> int:
    model = scene.model
    return int(model.jnt_qposadr[model.joint(f"{name}/free").id])


@pytest.mark.parametrize("container", ["black_cup", "red_bowl", "brown_box"])
def test_concave_objects_hold_a_brick(container: str) -> None:
    # A two-object scene with the brick parked aside, then dropped over the container.
    spec = SceneSpec("two", Path("two.yaml"), "two", (), (
        ObjectPlacement(container, container, (0.42, 0.0), 0.0, "objects[0]"),
        ObjectPlacement("yellow_lego", "yellow_lego", (0.42, 0.3), 0.0, "objects[1]")))
    scene = build_scene(spec)
    address = _free_joint_address(scene, "yellow_lego")
    scene.data.qpos[address:address + 3] = [0.42, 0.0, TABLE + 0.12]
    mujoco.mj_forward(scene.model, scene.data)
    scene.settle(1.5)
    brick = scene.data.xpos[scene.model.body("yellow_lego").id]
    assert np.hypot(brick[0] - 0.42, brick[1]) < 0.05
    assert TABLE < brick[2] < TABLE + 0.03


def test_cones_nest_when_stacked() -> None:
    spec = SceneSpec("cones", Path("cones.yaml"), "cones", (), (
        ObjectPlacement("orange_cone", "orange_cone", (0.42, 0.0), 0.0, "objects[0]"),
        ObjectPlacement("blue_cone", "blue_cone", (0.42, 0.3), 0.0, "objects[1]")))
    scene = build_scene(spec)
    address = _free_joint_address(scene, "blue_cone")
    scene.data.qpos[address:address + 3] = [0.42, 0.0, TABLE + 0.045]
    mujoco.mj_forward(scene.model, scene.data)
    scene.settle(1.5)
    lower = scene.data.xpos[scene.model.body("orange_cone").id]
    upper = scene.data.xpos[scene.model.body("blue_cone").id]
    assert np.hypot(*(upper - lower)[:2]) < 0.015
    assert 0.005 < upper[2] - lower[2] < 0.04
