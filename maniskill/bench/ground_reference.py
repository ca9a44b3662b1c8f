"""Reference keypoints for `msf bench ground`, from the object library's named part geometry.

`ground_references.yaml` (beside this file) says, per object and keypoint label, which part
holds the reference and which analytic point of it the description asks for (its header
lists the rules). Every point is where a straight line meets the part's geoms, by MuJoCo's
exact ray-geom intersection (`mju_rayGeom`), with the surface normal there. Nothing here
reads the keypoint resolver, its vocabulary or a sampled cloud, so an error measured
against these points is not circular; only the benchmark reads them.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
from numpy.typing import NDArray

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.scene_builder import BuiltScene, SceneInstance

Vector = NDArray[np.float64]

REFERENCES_FILE = Path(__file__).with_name("ground_references.yaml")
RULES = ("around", "side", "cable_middle", "opening", "none")
#: A rim is met this far [m] under the part's highest point: on the
#: faces of a wall up to 5 mm thick sloped up to 35°, below its slanted top end.
UNDER_TOP_M = 0.004
#: A geom this many times longer than wide is elongated: its sides are its long faces.
#: (A cylinder's length is twice its half-length, its width twice its radius.)
ELONGATED = 2.0
#: The edge of a part's top is met this far [m] inside its side.
EDGE_IN_M = 0.001
#: A box whose horizontal half-sizes differ by less than this [m] is square: no long axis.
SQUARE_M = 0.001
#: Lines start this far [m] outside the object.
OUTSIDE_M = 0.5
_UP = np.array([0.0, 0.0, 1.0])
_FIXED = {"left": np.array([0.0, 1.0, 0.0]), "right": np.array([0.0, -1.0, 0.0]), "up": _UP}
_GEOM = mujoco.mjtGeom


class ReferenceUndefined(Exception):
    """The reference cannot define this keypoint (`why`): it is counted, never invented."""

    def __init__(self, why: str) -> None:
        self.why = why
        super().__init__(why)


@dataclass(frozen=True)
class ReferenceRule:
    """One entry of `ground_references.yaml` (see its header)."""

    objects: tuple[str, ...]
    labels: tuple[str, ...]
    rule: str
    says: str | None = None
    parts: tuple[str, ...] = ()
    toward: str | None = None
    height: float | str | None = None
    from_top: float | None = None
    face: str = "outer"
    either_side: bool = False
    why: str | None = None

    def answers(self, obj: str, label: str, description: str) -> bool:
        """Whether this entry is the reference of `label` on library object `obj`."""
        return (obj in self.objects and label in self.labels
                and (self.says is None or self.says in description.lower()))


@dataclass(frozen=True)
class ReferencePoint:
    """A reference keypoint [m] in base_link, its unit outward normal, and the direction of
    the line that found it (an "opposite" takes the line's other end)."""

    position: Vector
    normal: Vector
    direction: Vector


@cache
def load_reference_rules(path: Path = REFERENCES_FILE) -> tuple[ReferenceRule, ...]:
    """The entries of the reference file, in order (raises KeyError or ValueError on a
    malformed entry, naming it)."""
    rules = []
    for i, entry in enumerate(read_yaml(path)["references"]):
        if entry.get("rule") not in RULES:
            raise ValueError(f"{path}: references[{i}]: rule must be one of {', '.join(RULES)}")
        rules.append(ReferenceRule(
            tuple(entry["objects"]), tuple(entry["labels"]), entry["rule"], entry.get("says"),
            tuple(entry.get("parts", ())), entry.get("toward"), entry.get("height"),
            entry.get("from_top"), entry.get("face", "outer"),
            bool(entry.get("either_side", False)), entry.get("why")))
    return tuple(rules)


def find_rule(rules: tuple[ReferenceRule, ...], obj: str, label: str,
              description: str) -> ReferenceRule | None:
    """The first entry answering `label` of `obj` with `description`, or None."""
    return next((r for r in rules if r.answers(obj, label, description)), None)


def _unit(vector: Vector) -> Vector:
    return np.asarray(vector / float(np.linalg.norm(vector)))


def _part_geoms(scene: BuiltScene, instance: SceneInstance, parts: tuple[str, ...]
                ) -> list[int]:
    prefixes = [f"{instance.id}/{p}" for p in parts]
    names = [n for n in instance.geoms
             if any(n == p or n.startswith(p + "/") for p in prefixes)]
    if not names:
        raise ReferenceUndefined(f"'{instance.id}' has no part {' or '.join(parts)}")
    return [scene.model.geom(n).id for n in names]


def _local_half(kind: int, size: Vector) -> Vector:
    if kind in (int(_GEOM.mjGEOM_BOX), int(_GEOM.mjGEOM_ELLIPSOID)):
        return np.asarray(size[:3])
    if kind == int(_GEOM.mjGEOM_SPHERE):
        return np.full(3, size[0])
    if kind == int(_GEOM.mjGEOM_CYLINDER):
        return np.array([size[0], size[0], size[1]])
    return np.array([size[0], size[0], size[1] + size[0]])  # a capsule


def _rotation(scene: BuiltScene, geom: int) -> Vector:
    return np.asarray(scene.data.geom_xmat[geom].reshape(3, 3))


def _top(scene: BuiltScene, geoms: list[int]) -> float:
    """The highest z [m] of the geoms' boxes (exact for upright boxes and cylinders)."""
    model = scene.model
    return max(float(scene.data.geom_xpos[g][2] + np.abs(_rotation(scene, g)[2])
                     @ _local_half(int(model.geom_type[g]), model.geom_size[g])) for g in geoms)


def _volume(scene: BuiltScene, geom: int) -> float:
    return float(np.prod(_local_half(int(scene.model.geom_type[geom]),
                                     scene.model.geom_size[geom])))


def _hit(scene: BuiltScene, geoms: list[int], origin: Vector, direction: Vector
         ) -> tuple[Vector, Vector]:
    """The first point where the line from `origin` along `direction` meets the geoms."""
    best: tuple[float, Vector] | None = None
    for g in geoms:
        normal = np.zeros(3)
        distance = mujoco.mju_rayGeom(scene.data.geom_xpos[g], scene.data.geom_xmat[g],
                                      scene.model.geom_size[g], origin, direction,
                                      int(scene.model.geom_type[g]), normal)
        if distance >= 0 and (best is None or distance < best[0]):
            best = (float(distance), normal)
    if best is None:
        raise ReferenceUndefined("the line misses the part")
    return origin + best[0] * direction, _unit(best[1])


def _short_axis(scene: BuiltScene, geom: int) -> Vector:
    rotation, kind = _rotation(scene, geom), int(scene.model.geom_type[geom])
    if kind == int(_GEOM.mjGEOM_BOX):
        flat = [i for i in range(3) if abs(rotation[2, i]) < 0.5]
        sizes = [float(scene.model.geom_size[geom][i]) for i in flat]
        if abs(sizes[0] - sizes[1]) < SQUARE_M:
            raise ReferenceUndefined("a square part has no long side faces")
        return rotation[:, flat[int(np.argmin(sizes))]]
    if kind in (int(_GEOM.mjGEOM_CYLINDER), int(_GEOM.mjGEOM_CAPSULE)):
        return _unit(np.cross(_UP, rotation[:, 2]))
    raise ReferenceUndefined("a round part has no short horizontal axis")


def _face_direction(scene: BuiltScene, geom: int, wanted: Vector) -> Vector:
    """The direction of the geom's face nearest `wanted` (see the module docstring). A side
    of an elongated geom (at least ELONGATED times longer than wide) is one of its long
    faces, never an end: "the left side of the handle" where the handle points left is the
    face along it that looks most to the left."""
    rotation, kind = _rotation(scene, geom), int(scene.model.geom_type[geom])
    size = scene.model.geom_size[geom]
    if kind == int(_GEOM.mjGEOM_BOX):
        ordered = sorted(range(3), key=lambda i: float(size[i]))
        long = ordered[2] if size[ordered[2]] >= ELONGATED * size[ordered[1]] else None
        candidates = [s * rotation[:, i] for i in range(3) for s in (1.0, -1.0) if i != long]
    elif kind == int(_GEOM.mjGEOM_CYLINDER):
        axis = rotation[:, 2]
        across = wanted - float(wanted @ axis) * axis
        if np.linalg.norm(across) < 1e-9:  # along the axis: any direction across it
            across = np.cross(axis, _UP if abs(float(axis @ _UP)) < 0.9 else np.eye(3)[0])
        ends = [] if size[1] >= ELONGATED * size[0] else [axis, -axis]
        candidates = [*ends, _unit(across)]
    else:
        return wanted
    return max(candidates, key=lambda c: float(c @ wanted))


@dataclass(frozen=True)
class _Place:
    """What a rule's directions are relative to."""

    centre: Vector
    anchor: int | None
    target: Vector | None
    done: Mapping[str, ReferencePoint]


def _direction(scene: BuiltScene, rule: ReferenceRule, place: _Place) -> Vector:
    toward = rule.toward or ""
    if toward in _FIXED:
        return _FIXED[toward]
    if toward.startswith("opposite "):
        other = place.done.get(toward.removeprefix("opposite "))
        if other is None:
            raise ReferenceUndefined(f"{toward}: that keypoint has no reference")
        return -other.direction
    if toward in ("robot", "away"):
        sign = -1.0 if toward == "robot" else 1.0
        return sign * _unit(np.array([place.centre[0], place.centre[1], 0.0]))
    if toward == "target":
        if place.target is None:
            raise ReferenceUndefined("the step has no target to be nearest")
        return _unit(np.array([*(place.target[:2] - place.centre[:2]), 0.0]))
    if toward == "short_axis" and place.anchor is not None:
        return _short_axis(scene, place.anchor)
    raise ValueError(f"unknown direction {toward!r} for rule {rule.rule}")


def _cable_middle(scene: BuiltScene, geoms: list[int]) -> tuple[Vector, Vector]:
    """The middle of a capsule chain's length and its direction there."""
    ordered = sorted(geoms, key=lambda g: int(scene.model.geom(g).name.rsplit("/", 1)[-1]))
    n, xpos = len(ordered), scene.data.geom_xpos
    if n % 2:
        middle = ordered[n // 2]
        return np.array(xpos[middle]), _rotation(scene, middle)[:, 2]
    a, b = ordered[n // 2 - 1], ordered[n // 2]
    return (xpos[a] + xpos[b]) / 2.0, _unit(xpos[b] - xpos[a])


def reference_point(scene: BuiltScene, instance: SceneInstance, spec: ObjectSpec,
                    rule: ReferenceRule, target: SceneInstance | None = None,
                    done: Mapping[str, ReferencePoint] | None = None) -> ReferencePoint:
    """The reference of `rule` on `instance` (library record `spec`) in `scene` now;
    `target`: the step's target (for "nearest the target"); `done`: the references of
    the step's keypoints so far (for "opposite").

    Raises:
        ReferenceUndefined: the rule is `none`, or its line or part does not exist here.
    """
    if rule.rule == "none":
        raise ReferenceUndefined(rule.why or "no reference")
    geoms = _part_geoms(scene, instance, rule.parts)
    done = done or {}
    body = np.array(scene.data.xpos[scene.model.body(instance.bodies[0]).id])
    aim = None if target is None else np.array(
        scene.data.xpos[scene.model.body(target.bodies[0]).id])
    if rule.rule == "opening":
        point = np.array([body[0], body[1], _top(scene, geoms)])
        return ReferencePoint(point, _UP.copy(), _UP.copy())
    if rule.rule == "cable_middle":
        middle, along = _cable_middle(scene, geoms)
        across = _unit(np.cross(_UP, along))
        toward = across if rule.toward == "short_axis" else _direction(
            scene, rule, _Place(middle, None, aim, done))
        point, normal = _hit(scene, geoms, middle + OUTSIDE_M * toward, -toward)
        return ReferencePoint(point, normal, toward)
    if rule.rule == "side":
        anchor = max(geoms, key=lambda g: _volume(scene, g))
        centre = np.array(scene.data.geom_xpos[anchor])
        wanted = _direction(scene, rule, _Place(centre, anchor, aim, done))
        toward = wanted if rule.toward and rule.toward.startswith("opposite ") else \
            _face_direction(scene, anchor, wanted)
        point, normal = _hit(scene, geoms, centre + OUTSIDE_M * toward, -toward)
        if rule.height == "top":  # the edge of its top: on the top, just inside the side
            above = point - EDGE_IN_M * toward + OUTSIDE_M * _UP
            point, normal = _hit(scene, geoms, above, -_UP)
        return ReferencePoint(point, normal, toward)
    # around: a horizontal line through the object's vertical axis.
    low, _ = spec.bounds()
    bottom = float(body[2] + low[2])
    if rule.height == "rim":
        z = _top(scene, geoms) - UNDER_TOP_M
    elif rule.from_top is not None:
        z = bottom + (1.0 - float(rule.from_top)) * spec.height
    else:
        z = bottom + float(rule.height or 0.5) * spec.height
    centre = np.array([body[0], body[1], z])
    toward = _direction(scene, rule, _Place(centre, None, aim, done))
    if rule.face == "inner":
        point, normal = _hit(scene, geoms, centre, toward)
    else:
        point, normal = _hit(scene, geoms, centre + OUTSIDE_M * toward, -toward)
    return ReferencePoint(point, normal, toward)
