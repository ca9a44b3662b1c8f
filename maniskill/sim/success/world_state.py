"""Reading object state from the simulator, for the success predicates only.

Nothing upstream of the success predicates may read object poses from MuJoCo (perception
sees images, depth and masks); these readers are the one place that does, and only
`maniskill.sim.success` imports them.
"""

from typing import TYPE_CHECKING

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np

from maniskill.sim.success.success_errors import PredicateWorldError

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene, SceneInstance


def instance(world: "BuiltScene", predicate: str, ident: str) -> "SceneInstance":
    """The scene object `ident`.

    Raises:
        PredicateWorldError: the world has no such object (its objects listed).
    """
    try:
        return world.instance(ident)
    except KeyError:
        raise PredicateWorldError(predicate, ident, (i.id for i in world.instances)) from None


def body_frame(world: "BuiltScene", body: str) -> tuple[np.ndarray, np.ndarray]:
    """(origin [m], 3x3 rotation) of body `body` in the world (base_link).

    Raises:
        KeyError: no such body.
    """
    i = world.model.body(body).id
    return world.data.xpos[i].copy(), world.data.xmat[i].reshape(3, 3).copy()


def centre_of_mass(world: "BuiltScene", bodies: tuple[str, ...]) -> np.ndarray:
    """The mass-weighted centre [m] (base_link) of `bodies`' centres of mass."""
    ids = [world.model.body(name).id for name in bodies]
    masses = world.model.body_mass[ids]
    centre: np.ndarray = (masses[:, None] * world.data.xipos[ids]).sum(axis=0) / masses.sum()
    return centre


def body_centres(world: "BuiltScene", bodies: tuple[str, ...]) -> np.ndarray:
    """Each body's centre of mass [m] (N x 3, base_link)."""
    ids = [world.model.body(name).id for name in bodies]
    centres: np.ndarray = world.data.xipos[ids].copy()
    return centres


def joint_value(world: "BuiltScene", predicate: str, joint: str) -> float:
    """The position [rad or m] of hinge or slide `joint`.

    Raises:
        PredicateWorldError: no such joint.
    """
    i = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_JOINT, joint)
    if i < 0:
        raise PredicateWorldError(predicate, joint,
                                  (world.model.joint(k).name for k in range(world.model.njnt)))
    return float(world.data.qpos[world.model.jnt_qposadr[i]])


def flex_vertices(world: "BuiltScene", predicate: str, flex: str) -> np.ndarray:
    """The vertex positions [m] (N x 3, base_link) of flex `flex`, in MuJoCo's order.

    Raises:
        PredicateWorldError: no such flex.
    """
    i = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_FLEX, flex)
    if i < 0:
        raise PredicateWorldError(predicate, flex, (
            mujoco.mj_id2name(world.model, mujoco.mjtObj.mjOBJ_FLEX, k) or ""
            for k in range(world.model.nflex)))
    start, count = world.model.flex_vertadr[i], world.model.flex_vertnum[i]
    vertices: np.ndarray = world.data.flexvert_xpos[start:start + count].copy()
    return vertices
