"""The oracle's sensing: a dense, exact coloured point cloud of one scene object, sampled on
the surfaces of its geoms where the simulator has them now (a cloth: its vertices).

This reads the simulator's true geometry; only the oracle grounder and the success
predicates may. The cloud carries no part names: the keypoint resolver sees points, normals
and colours, as it would from cameras.
"""

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
from numpy.typing import NDArray

from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.sim.scene_builder import BuiltScene, SceneInstance

Vector = NDArray[np.float64]

#: The spacing [m] of the sampled points on every surface.
SPACING = 0.004
#: A point this far [m] inside another geom of the same object is buried: no camera sees it.
BURIED_M = 0.0005
_GEOM = mujoco.mjtGeom


def _grid(low: Vector, high: Vector, spacing: float | tuple[float, float]
          ) -> tuple[Vector, Vector]:
    """A regular grid over the rectangle [low, high] (2 values each), `spacing` apart (one
    value, or one per axis): its u and v columns."""
    du, dv = (spacing, spacing) if isinstance(spacing, float) else spacing
    u = np.linspace(low[0], high[0], max(2, int(np.ceil((high[0] - low[0]) / du)) + 1))
    v = np.linspace(low[1], high[1], max(2, int(np.ceil((high[1] - low[1]) / dv)) + 1))
    uu, vv = np.meshgrid(u, v)
    return uu.ravel(), vv.ravel()


def _box(size: Vector, spacing: float) -> tuple[Vector, Vector]:
    points, normals = [], []
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        u, v = _grid(-size[others], size[others], spacing)
        for sign in (-1.0, 1.0):
            p = np.zeros((u.size, 3))
            p[:, others[0]], p[:, others[1]], p[:, axis] = u, v, sign * size[axis]
            n = np.zeros_like(p)
            n[:, axis] = sign
            points.append(p)
            normals.append(n)
    return np.vstack(points), np.vstack(normals)


def _tube(radius: float, half: float, spacing: float) -> tuple[Vector, Vector]:
    """The side of a z-aligned cylinder of `radius` from -half to +half."""
    # The angle steps by an arc of `spacing`, the height by `spacing` itself.
    angle, z = _grid(np.array([0.0, -half]), np.array([2 * np.pi, half]),
                     (spacing / radius, spacing))
    ring = np.column_stack([np.cos(angle), np.sin(angle), np.zeros_like(angle)])
    points = ring * radius
    points[:, 2] = z
    return points, ring


def _disc(radius: float, z: float, sign: float, spacing: float) -> tuple[Vector, Vector]:
    u, v = _grid(np.array([-radius, -radius]), np.array([radius, radius]), spacing)
    inside = u**2 + v**2 <= radius**2
    points = np.column_stack([u[inside], v[inside], np.full(int(inside.sum()), z)])
    normals = np.zeros_like(points)
    normals[:, 2] = sign
    return points, normals


def _ellipsoid(axes: Vector, spacing: float) -> tuple[Vector, Vector]:
    """A Fibonacci lattice on the unit sphere, stretched to `axes` (normals: the gradient)."""
    count = max(64, int(4 * np.pi * float(np.mean(axes)) ** 2 / spacing**2))
    k = np.arange(count) + 0.5
    polar, turn = np.arccos(1 - 2 * k / count), np.pi * (1 + 5**0.5) * k
    unit = np.column_stack([np.cos(turn) * np.sin(polar), np.sin(turn) * np.sin(polar),
                            np.cos(polar)])
    points = unit * axes
    normals = points / axes**2
    return points, normals / np.linalg.norm(normals, axis=1, keepdims=True)


def _local_surface(kind: int, size: Vector, spacing: float) -> tuple[Vector, Vector]:
    """Points and outward normals on a primitive in its own frame."""
    if kind == int(_GEOM.mjGEOM_BOX):
        return _box(size, spacing)
    if kind == int(_GEOM.mjGEOM_CYLINDER):
        parts = [_tube(size[0], size[1], spacing), _disc(size[0], size[1], 1.0, spacing),
                 _disc(size[0], -size[1], -1.0, spacing)]
        return np.vstack([p for p, _ in parts]), np.vstack([n for _, n in parts])
    if kind == int(_GEOM.mjGEOM_SPHERE):
        return _ellipsoid(np.full(3, size[0]), spacing)
    if kind == int(_GEOM.mjGEOM_ELLIPSOID):
        return _ellipsoid(size[:3], spacing)
    if kind == int(_GEOM.mjGEOM_CAPSULE):
        cap, cap_normals = _ellipsoid(np.full(3, size[0]), spacing)
        cap[:, 2] += np.where(cap[:, 2] >= 0.0, size[1], -size[1])
        side, side_normals = _tube(size[0], size[1], spacing)
        return np.vstack([cap, side]), np.vstack([cap_normals, side_normals])
    return np.zeros((0, 3)), np.zeros((0, 3))  # planes, meshes: no object is made of them


def _inside(kind: int, size: Vector, local: Vector) -> NDArray[np.bool_]:
    """Which of the points (in a primitive's own frame) lie more than BURIED_M inside it."""
    e = BURIED_M
    radial = np.linalg.norm(local[:, :2], axis=1)
    if kind == int(_GEOM.mjGEOM_BOX):
        return np.asarray(np.all(np.abs(local) < size[:3] - e, axis=1))
    if kind == int(_GEOM.mjGEOM_CYLINDER):
        return np.asarray((radial < size[0] - e) & (np.abs(local[:, 2]) < size[1] - e))
    if kind == int(_GEOM.mjGEOM_SPHERE):
        return np.asarray(np.linalg.norm(local, axis=1) < size[0] - e)
    if kind == int(_GEOM.mjGEOM_ELLIPSOID):
        return np.asarray(np.linalg.norm(local / (size[:3] - e), axis=1) < 1.0)
    if kind == int(_GEOM.mjGEOM_CAPSULE):
        along = np.clip(local[:, 2], -size[1], size[1])
        offset = local - np.column_stack([np.zeros((len(local), 2)), along])
        return np.asarray(np.linalg.norm(offset, axis=1) < size[0] - e)
    return np.zeros(len(local), dtype=bool)


def _geom_cloud(scene: BuiltScene, geom: int, spacing: float) -> tuple[Vector, Vector, Vector]:
    model, data = scene.model, scene.data
    local, normals = _local_surface(int(model.geom_type[geom]), model.geom_size[geom], spacing)
    rotation = data.geom_xmat[geom].reshape(3, 3)
    colour = np.tile(model.geom_rgba[geom][:3], (len(local), 1))
    return local @ rotation.T + data.geom_xpos[geom], normals @ rotation.T, colour


def _cloth_cloud(scene: BuiltScene, instance: SceneInstance) -> ColouredCloud:
    """A cloth's two faces: each vertex's sphere top and bottom (the sheet is `radius` thick
    on either side of its vertices), facing up and down as a cloth lying on the table does.
    The vertices alone would make a sheet of no height that a grasp's pads cannot cover."""
    model = scene.model
    flex = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, instance.id)
    start, count = model.flex_vertadr[flex], model.flex_vertnum[flex]
    vertices = scene.data.flexvert_xpos[start:start + count]
    up = np.array([0.0, 0.0, float(model.flex_radius[flex])])
    points = np.vstack([vertices + up, vertices - up])
    normals = np.vstack([np.tile([0.0, 0.0, 1.0], (count, 1)),
                         np.tile([0.0, 0.0, -1.0], (count, 1))])
    colours = np.tile(model.flex_rgba[flex][:3], (2 * count, 1))
    return ColouredCloud(instance.id, points, normals, colours)


def sample_cloud(scene: BuiltScene, instance: SceneInstance,
                 spacing: float = SPACING) -> ColouredCloud:
    """The exact coloured cloud of `instance` now: every geom of its bodies sampled every
    `spacing` [m], less what lies inside another of them (a cloth: its vertices), in
    base_link (the world frame)."""
    bodies = {scene.model.body(name).id for name in instance.bodies}
    geoms = [g for g in range(scene.model.ngeom) if int(scene.model.geom_bodyid[g]) in bodies]
    if not geoms and instance.bodies:
        return _cloth_cloud(scene, instance)
    parts = [_geom_cloud(scene, g, spacing) for g in geoms]
    points, normals, colours = (np.vstack([p[k] for p in parts]) for k in range(3))
    owner = np.concatenate([np.full(len(p[0]), g) for g, p in zip(geoms, parts, strict=True)])
    # Where geoms overlap (a cable's capsules at their joints, ears set into a head), the
    # surface of one inside the other is no surface at all: drop it.
    seen = np.ones(len(points), dtype=bool)
    model, data = scene.model, scene.data
    for g in geoms:
        local = (points - data.geom_xpos[g]) @ data.geom_xmat[g].reshape(3, 3)
        seen &= ~(_inside(int(model.geom_type[g]), model.geom_size[g], local) & (owner != g))
    return ColouredCloud(instance.id, points[seen], normals[seen], colours[seen])


def part_cloud(scene: BuiltScene, instance: SceneInstance, part: str,
               spacing: float = SPACING) -> ColouredCloud:
    """The exact cloud of one named part of `instance` (its geoms named `{id}/{part}` or
    `{id}/{part}/{k}`): the truth a benchmark or a test checks the resolver against. The
    resolver itself never sees part names.

    Raises:
        KeyError: the object has no such part.
    """
    model = scene.model
    prefix = f"{instance.id}/{part}"
    geoms = [g for g in range(model.ngeom)
             if model.geom(g).name == prefix or model.geom(g).name.startswith(prefix + "/")]
    if not geoms:
        raise KeyError(f"'{instance.id}' has no part '{part}'")
    parts = [_geom_cloud(scene, g, spacing) for g in geoms]
    return ColouredCloud(f"{instance.id}/{part}", np.vstack([p for p, _, _ in parts]),
                         np.vstack([n for _, n, _ in parts]), np.vstack([c for _, _, c in parts]))
