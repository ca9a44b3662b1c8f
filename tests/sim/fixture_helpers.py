"""Helpers for the fixture and success tests: scenes from the shipped files, direct state
setting (the tests' privilege: the code under test only reads it)."""

from pathlib import Path

import mujoco
import numpy as np

from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import ObjectPlacement, SceneSpec, find_scene, load_scene_spec
from maniskill.sim.success import SuccessResult

TABLE = 0.75


def shipped_scene(name: str, seed: int = 0) -> BuiltScene:
    """A scene of examples/scenes/, built for `seed`."""
    return build_scene(load_scene_spec(find_scene(name)), seed)


def placed_scene(*objects: tuple[str, float, float]) -> BuiltScene:
    """A scene of library objects (name, x, y) at yaw 0, each its own id."""
    placements = tuple(ObjectPlacement(name, name, (x, y), 0.0, f"objects[{k}]")
                       for k, (name, x, y) in enumerate(objects))
    return build_scene(SceneSpec("test", Path("test.yaml"), "test", (), placements))


def set_joint(scene: BuiltScene, joint: str, value: float) -> None:
    """Sets a hinge or slide joint's position [rad or m], at rest, and runs forward."""
    i = scene.model.joint(joint).id
    scene.data.qpos[scene.model.jnt_qposadr[i]] = value
    scene.data.qvel[scene.model.jnt_dofadr[i]] = 0.0
    mujoco.mj_forward(scene.model, scene.data)


def set_free_body(scene: BuiltScene, body: str, position: tuple[float, float, float]) -> None:
    """Moves free body `body` to `position` [m], upright and at rest, and runs forward."""
    joint = scene.model.body(body).jntadr[0]
    address = scene.model.jnt_qposadr[joint]
    scene.data.qpos[address:address + 7] = [*position, 1.0, 0.0, 0.0, 0.0]
    dof = scene.model.jnt_dofadr[joint]
    scene.data.qvel[dof:dof + 6] = 0.0
    mujoco.mj_forward(scene.model, scene.data)


def apply_joint_force(scene: BuiltScene, joint: str, force: float, seconds: float) -> None:
    """Pushes joint `joint` with a generalised force [N or N m] for `seconds` [s]."""
    dof = scene.model.jnt_dofadr[scene.model.joint(joint).id]
    scene.data.qfrc_applied[dof] = force
    scene.settle(seconds)
    scene.data.qfrc_applied[dof] = 0.0


def verdict(result: SuccessResult) -> tuple[bool, float]:
    """(passed, measured) of a result, for compact asserts."""
    return result.passed, result.measured


def body_ids(scene: BuiltScene, bodies: tuple[str, ...]) -> np.ndarray:
    """The ids of `bodies`."""
    return np.array([scene.model.body(b).id for b in bodies])
