"""Helpers for the scene tests: one-object scenes and contact checks."""

from pathlib import Path

import mujoco
import numpy as np

from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import ObjectPlacement, SceneSpec


def single_object_scene(name: str, x: float = 0.42, y: float = 0.0,
                        yaw: float = 0.3) -> BuiltScene:
    """A scene holding only library object `name` at a fixed pose."""
    placement = ObjectPlacement(name, name, (x, y), yaw, "objects[0]")
    return build_scene(SceneSpec("one", Path("one.yaml"), "one object", (), (placement,)))


def penetrations(scene: BuiltScene, depth: float = 1e-4) -> list[tuple[str, str, float]]:
    """Contacts deeper than `depth` [m] between geoms of different instances, or between an
    instance and the robot (pairs of geom or flex names and the distance)."""
    instance = scene.geom_instances()
    robot_bodies = {scene.model.body(n).id for n in _robot_bodies(scene)}
    found = []
    for k in range(scene.data.ncon):
        contact = scene.data.contact[k]
        if contact.dist >= -depth or contact.geom[0] < 0 or contact.geom[1] < 0:
            continue
        g1, g2 = int(contact.geom[0]), int(contact.geom[1])
        a, b = int(instance[g1]), int(instance[g2])
        robot = {int(scene.model.geom_bodyid[g]) in robot_bodies for g in (g1, g2)}
        if (a != b and a and b) or (any(robot) and (a or b)):
            found.append((scene.model.geom(g1).name, scene.model.geom(g2).name,
                          float(contact.dist)))
    return found


def _robot_bodies(scene: BuiltScene) -> list[str]:
    names = [scene.model.body(i).name for i in range(scene.model.nbody)]
    ours = {b for i in scene.instances for b in i.bodies} | {"world", "table"}
    return [n for n in names if n not in ours]


def body_speeds(scene: BuiltScene, bodies: tuple[str, ...]) -> np.ndarray:
    """The linear speeds [m/s] of `bodies`."""
    velocity = np.zeros(6)
    speeds = []
    for name in bodies:
        mujoco.mj_objectVelocity(scene.model, scene.data, mujoco.mjtObj.mjOBJ_BODY,
                                 scene.model.body(name).id, velocity, 0)
        speeds.append(float(np.linalg.norm(velocity[3:])))
    return np.array(speeds)
