"""Helpers for the goal tests: put scene objects in their goal state by hand (the tests'
privilege: the code under test only reads the state).

Rigid objects are set through their free joint; a cable is coiled (its bend joints set)
and moved with its root; a cloth's vertices are moved rigidly together. Several objects
bound for one container are packed side by side from their footprints.
"""

import itertools
import math
from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.success import hollow_of

#: Objects are let go this far [m] above where they rest.
DROP = 0.004
#: Packed objects keep this gap [m] between each other and from the walls.
GAP = 0.006
#: A coiled cable's ring leaves this many segments' length open between its plugs.
RING_GAP = 2.5


@dataclass(frozen=True)
class Slot:
    """Where one object goes in a container: its footprint's centre (x, y) [m] and yaw
    [rad] in the container's frame, `lift` [m] above the floor (on what lies below)."""

    id: str
    x: float
    y: float
    yaw: float
    lift: float = 0.0


def spec_of(scene: BuiltScene, ident: str) -> ObjectSpec:
    """The library object of scene object `ident`."""
    return load_object_library().get(scene.instance(ident).object)


def floor_height(spec: ObjectSpec) -> float:
    """The top of a container's `bottom` part [m], in its frame."""
    return max(p.pos[2] + float(p.half_extents()[2]) for p in spec.primitives
               if p.part == "bottom")


def inner_half(spec: ObjectSpec) -> tuple[float, float]:
    """The half-sizes (x, y) [m] of a container's floor inside its walls (a round one's
    radius twice), from the wall pieces' centres less half their thickness."""
    hollow = hollow_of(spec)
    assert hollow is not None, f"'{spec.name}' is not a container"
    half_wall = min(min(p.size) for p in spec.primitives if p.part == "wall")
    bottom = next(p for p in spec.primitives if p.part == "bottom")
    if hollow.round:
        radius = min(hollow.half[0], bottom.size[0]) - half_wall
        return radius, radius
    return hollow.half[0] - half_wall, hollow.half[1] - half_wall


def _frame(scene: BuiltScene, body: str) -> tuple[np.ndarray, np.ndarray]:
    i = scene.model.body(body).id
    return scene.data.xpos[i].copy(), scene.data.xmat[i].reshape(3, 3).copy()


def _size(spec: ObjectSpec) -> tuple[float, float]:
    """The footprint's (x, y) extent [m] of an object as it lies (a cable coiled)."""
    if spec.cable is not None:
        diameter = 2 * _ring(spec)[1] + 2 * spec.cable.radius
        return diameter, diameter
    x0, x1, y0, y1 = spec.footprint
    return x1 - x0, y1 - y0


def _shelves(sizes: list[tuple[str, float, float]], width: float, depth: float,
             ) -> list[tuple[str, float, float]] | None:
    """Rows along x, filled in turn along y: each (id, x, y) of a rectangle's centre from
    the corner, or None when they do not fit `width` x `depth` [m]."""
    placed, x, y, row = [], GAP, GAP, 0.0
    for ident, w, d in sizes:
        if x + w + GAP > width:
            x, y, row = GAP, y + row + GAP, 0.0
        if x + w + GAP > width or y + d + GAP > depth:
            return None
        placed.append((ident, x + w / 2, y + d / 2))
        x, row = x + w + GAP, max(row, d)
    return placed


def pack(scene: BuiltScene, idents: tuple[str, ...], target: str,
         pile: bool = False) -> tuple[Slot, ...]:
    """Slots for `idents` side by side on `target`'s floor, from their footprints: shelf
    packings over every order and quarter turn, the first that fits inside the hollow;
    with `pile`, where none does but each fits alone, a pile at the centre (the largest at
    the bottom), as bricks fall into a cup too narrow for two.

    Raises:
        AssertionError: no packing fits (the footprints and the hollow named).
    """
    hollow = hollow_of(spec_of(scene, target))
    assert hollow is not None, f"'{target}' is not a container"
    inner = [2 * h for h in inner_half(spec_of(scene, target))]
    sizes = {i: _size(spec_of(scene, i)) for i in idents}
    for order in itertools.permutations(idents):
        for turns in itertools.product((0, 1), repeat=len(order)):
            rects = [(i, *(sizes[i][::-1] if t else sizes[i]))
                     for i, t in zip(order, turns, strict=True)]
            placed = _shelves(rects, inner[0], inner[1])
            if placed is None:
                continue
            slots = tuple(Slot(i, x - inner[0] / 2, y - inner[1] / 2, math.pi / 2 * t)
                          for (i, x, y), t in zip(placed, turns, strict=True))
            if _centred(slots, sizes, hollow.round, inner[0] / 2):
                return _recentre(slots, sizes)
    if pile and all(_fits_alone(sizes[i], inner, hollow.round) for i in idents):
        return _pile(scene, sorted(idents, key=lambda i: -sizes[i][0] * sizes[i][1]))
    raise AssertionError(f"no packing of {sizes} fits the hollow {inner} of '{target}'")


def _fits_alone(size: tuple[float, float], inner: list[float], round_: bool) -> bool:
    if round_:
        return math.hypot(*size) / 2 <= inner[0] / 2 - GAP / 2
    return all(a <= b for a, b in zip(sorted(size), sorted(inner), strict=True))


def _pile(scene: BuiltScene, idents: list[str]) -> tuple[Slot, ...]:
    slots, lift = [], 0.0
    for ident in idents:
        slots.append(Slot(ident, 0.0, 0.0, 0.0, lift))
        lift += spec_of(scene, ident).height + DROP
    return tuple(slots)


def _corners(slot: Slot, size: tuple[float, float]) -> np.ndarray:
    w, d = (size[::-1] if slot.yaw else size)
    return np.array([[slot.x + sx * w / 2, slot.y + sy * d / 2]
                     for sx in (-1, 1) for sy in (-1, 1)])


def _recentre(slots: tuple[Slot, ...], sizes: dict[str, tuple[float, float]],
              ) -> tuple[Slot, ...]:
    points = np.vstack([_corners(s, sizes[s.id]) for s in slots])
    mid = (points.min(axis=0) + points.max(axis=0)) / 2
    return tuple(Slot(s.id, s.x - mid[0], s.y - mid[1], s.yaw, s.lift) for s in slots)


def _centred(slots: tuple[Slot, ...], sizes: dict[str, tuple[float, float]], round_: bool,
             radius: float) -> bool:
    if not round_:
        return True
    points = np.vstack([_corners(s, sizes[s.id]) for s in _recentre(slots, sizes)])
    return bool(np.hypot(points[:, 0], points[:, 1]).max() <= radius - GAP / 2)


def long_side_slot(scene: BuiltScene, ident: str, target: str) -> Slot:
    """The slot of one object alone in `target`: centred, its longer side along the
    hollow's longer side."""
    hollow = hollow_of(spec_of(scene, target))
    assert hollow is not None, f"'{target}' is not a container"
    w, d = _size(spec_of(scene, ident))
    turn = (w > d) != (hollow.half[0] >= hollow.half[1])
    return Slot(ident, 0.0, 0.0, math.pi / 2 if turn else 0.0)


def place_in(scene: BuiltScene, slot: Slot, target: str) -> None:
    """Sets object `slot.id` at rest on `target`'s floor (or `slot.lift` [m] higher) at the
    slot, `DROP` above it; runs forward."""
    origin, rotation = _frame(scene, target)
    floor = floor_height(spec_of(scene, target)) + slot.lift + DROP
    place_at(scene, slot.id, origin + rotation @ [slot.x, slot.y, floor],
             rotation @ Rotation.from_euler("z", slot.yaw).as_matrix())


def place_at(scene: BuiltScene, ident: str, bottom: np.ndarray, rotation: np.ndarray) -> None:
    """Sets object `ident` so that the middle of its footprint's bottom is at `bottom` [m]
    (world), turned `rotation`, at rest; a cable coiled, a cloth moved rigidly."""
    spec = spec_of(scene, ident)
    if spec.cloth is not None:
        _move_cloth(scene, ident, bottom, rotation)
    elif spec.cable is not None:
        _coil_cable(scene, ident, spec, bottom, rotation)
    else:
        x0, x1, y0, y1 = spec.footprint
        low, _ = spec.bounds()
        centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2, float(low[2])])
        _set_free(scene, ident, bottom - rotation @ centre, rotation)
    mujoco.mj_forward(scene.model, scene.data)


def _set_free(scene: BuiltScene, body: str, position: np.ndarray, rotation: np.ndarray) -> None:
    joint = scene.model.body(body).jntadr[0]
    address, dof = scene.model.jnt_qposadr[joint], scene.model.jnt_dofadr[joint]
    x, y, z, w = Rotation.from_matrix(rotation).as_quat()
    scene.data.qpos[address:address + 7] = [*position, w, x, y, z]
    scene.data.qvel[dof:dof + 6] = 0.0


def _ring(spec: ObjectSpec) -> tuple[float, float]:
    """(turn per bend joint [rad], circumradius [m]) of a cable coiled into an open ring:
    n segments on a regular polygon of n + `RING_GAP` sides, so its plugs do not touch."""
    assert spec.cable is not None
    turn = 2 * math.pi / (spec.cable.segments + RING_GAP)
    step = spec.cable.length / spec.cable.segments
    return turn, step / (2 * math.sin(turn / 2))


def _coil_cable(scene: BuiltScene, ident: str, spec: ObjectSpec, bottom: np.ndarray,
                rotation: np.ndarray) -> None:
    """Every bend joint turns the chain by the same angle about z; the root (the chain's
    start, heading +x) is set so the ring's centre is at `bottom`."""
    assert spec.cable is not None
    turn, _ = _ring(spec)
    x, y, z, w = Rotation.from_euler("z", turn).as_quat()
    for k in range(1, spec.cable.segments):
        joint = scene.model.joint(f"{ident}/bend{k}")
        address, dof = joint.qposadr[0], joint.dofadr[0]
        scene.data.qpos[address:address + 4] = [w, x, y, z]
        scene.data.qvel[dof:dof + 3] = 0.0
    step = spec.cable.length / spec.cable.segments
    centre = np.array([step / 2, step / (2 * math.tan(turn / 2)), 0.0])
    _set_free(scene, ident, bottom - rotation @ centre, rotation)


def _move_cloth(scene: BuiltScene, ident: str, bottom: np.ndarray,
                rotation: np.ndarray) -> None:
    """Moves every vertex body of cloth `ident` rigidly: their start pattern, centred on
    `bottom`, turned by `rotation`."""
    bodies = scene.instance(ident).bodies
    ids = [scene.model.body(b).id for b in bodies]
    start = scene.model.body_pos[ids].copy()     # slide joints measure from here
    laid = Rotation.from_euler("z", scene.layout.pose(ident).yaw).as_matrix()
    middle = start.mean(axis=0)
    flex = mujoco.mj_name2id(scene.model, mujoco.mjtObj.mjOBJ_FLEX, ident)
    middle[2] = start[:, 2].min() - float(scene.model.flex_radius[flex])
    target = bottom + (start - middle) @ laid @ rotation.T      # un-turned, then turned
    for k, i in enumerate(ids):
        frame = Rotation.from_quat(scene.model.body_quat[i], scalar_first=True).as_matrix()
        for j in range(scene.model.body_jntnum[i]):
            joint = scene.model.body_jntadr[i] + j
            axis = frame @ scene.model.jnt_axis[joint]
            scene.data.qpos[scene.model.jnt_qposadr[joint]] = float(
                axis @ (target[k] - start[k]))
            scene.data.qvel[scene.model.jnt_dofadr[joint]] = 0.0
