"""The robot as one neutral record, from which the URDF and the MJCF are both written.

`describe(spec)` turns facts.yaml + robot.yaml into links with primitive shapes and
inertias (computed from those shapes and the facts' masses), joints, fixed frames
(tool-centre points, camera optical frames) and cameras. The writers only format this
record, so the two files agree by construction; tests check it through both engines.
"""

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from maniskill.robot.control_spec import ControlSpec
from maniskill.robot.errors import RobotFileError
from maniskill.robot.facts import JointFact
from maniskill.robot.frame_offset import FrameOffset
from maniskill.robot.robot_spec import RobotSpec
from maniskill.robot.rotations import z_to_direction

ShapeKind = Literal["box", "capsule", "cylinder"]
Surface = Literal["body", "pad"]
Vector = NDArray[np.float64]

_COLOURS = {
    "base": (0.25, 0.25, 0.27, 1.0),
    "wheel": (0.08, 0.08, 0.08, 1.0),
    "torso": (0.85, 0.85, 0.82, 1.0),
    "arm": (0.55, 0.56, 0.58, 1.0),
    "gripper": (0.18, 0.18, 0.2, 1.0),
    "pad": (0.05, 0.05, 0.05, 1.0),
    "camera": (0.1, 0.1, 0.12, 1.0),
}


@dataclass(frozen=True)
class Shape:
    """A primitive in its link's frame [m].

    box: centred at `start` with axes `rotation` and half sizes `size`;
    capsule / cylinder: the segment `start` → `end` of radius `size[0]`.
    `surface` "pad" marks finger pads (the gripper's contact surfaces).
    """

    name: str
    kind: ShapeKind
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    size: tuple[float, float, float]
    rotation: tuple[tuple[float, float, float], ...]
    rgba: tuple[float, float, float, float]
    surface: Surface = "body"

    @property
    def centre(self) -> Vector:
        """The shape's centre [m] in the link frame."""
        centre: Vector = (np.array(self.start) + np.array(self.end)) / 2.0
        return centre

    @property
    def length(self) -> float:
        """The segment length [m] (0 for a box)."""
        return float(np.linalg.norm(np.subtract(self.end, self.start)))

    @property
    def axes(self) -> Vector:
        """The shape's axes in the link frame (3x3); a segment's axis is its z."""
        if self.kind == "box":
            return np.array(self.rotation, dtype=float)
        return z_to_direction(tuple(np.subtract(self.end, self.start)))

    @property
    def volume(self) -> float:
        """[m³] (a capsule counts as its cylinder: its end caps overlap the neighbours)."""
        if self.kind == "box":
            return 8.0 * self.size[0] * self.size[1] * self.size[2]
        return math.pi * self.size[0] ** 2 * self.length


@dataclass(frozen=True)
class Inertial:
    """Mass [kg], centre of mass [m] and inertia tensor [kg·m²] about it, in the link frame."""

    mass: float
    com: tuple[float, float, float]
    inertia: tuple[tuple[float, float, float], ...]


@dataclass(frozen=True)
class Link:
    """A link: its shapes and inertial (None: massless, carried by its parent)."""

    name: str
    shapes: tuple[Shape, ...]
    inertial: Inertial | None


@dataclass(frozen=True)
class Camera:
    """A camera in its mount link: `optical` is its optical frame; vertical field of view."""

    name: str
    optical: FrameOffset
    fovy_deg: float


@dataclass(frozen=True)
class RobotDescription:
    """Everything both description files contain, parent before child; `control` and
    `grippers` (each gripper group's two finger joints) are used by the MJCF only."""

    robot: str
    base_link: str
    links: tuple[Link, ...]
    joints: tuple[JointFact, ...]
    frames: tuple[FrameOffset, ...]
    cameras: tuple[Camera, ...]
    pad_friction: float
    max_image: tuple[int, int]
    home: dict[str, float]
    control: ControlSpec
    grippers: dict[str, tuple[str, str]]

    def link(self, name: str) -> Link:
        """The link `name`.

        Raises:
            KeyError: no such link (names come from the same spec, so this is a bug).
        """
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(name)


def _t(vector: Vector | tuple[float, ...]) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in vector)
    return x, y, z


def _rows(matrix: Vector) -> tuple[tuple[float, float, float], ...]:
    return tuple(_t(row) for row in np.asarray(matrix, dtype=float))


_IDENTITY = _rows(np.eye(3))


def _box(name: str, centre: Vector | tuple[float, ...], half: tuple[float, float, float],
         rgba: tuple[float, float, float, float], rotation: Vector | None = None,
         surface: Surface = "body") -> Shape:
    c = _t(centre)
    axes = _IDENTITY if rotation is None else _rows(rotation)
    return Shape(name, "box", c, c, half, axes, rgba, surface)


def _segment(name: str, kind: ShapeKind, start: tuple[float, ...], end: tuple[float, ...],
             radius: float, rgba: tuple[float, float, float, float]) -> Shape:
    return Shape(name, kind, _t(start), _t(end), (radius, 0.0, 0.0), _IDENTITY, rgba)


def _shape_inertia(shape: Shape, mass: float) -> Vector:
    """The inertia tensor [kg·m²] of a solid shape of `mass` about its centre, link axes."""
    if shape.kind == "box":
        a, b, c = (2.0 * h for h in shape.size)
        principal = np.diag([b * b + c * c, a * a + c * c, a * a + b * b]) * mass / 12.0
    else:
        r, length = shape.size[0], shape.length
        across = mass * (3.0 * r * r + length * length) / 12.0
        principal = np.diag([across, across, mass * r * r / 2.0])
    axes = shape.axes
    tensor: Vector = axes @ principal @ axes.T
    return tensor


def _inertial(shapes: tuple[Shape, ...], mass: float) -> Inertial:
    """Spreads `mass` [kg] over `shapes` by volume (uniform density)."""
    volumes = np.array([shape.volume for shape in shapes])
    masses = mass * volumes / volumes.sum()
    centres = np.array([shape.centre for shape in shapes])
    com = (masses[:, None] * centres).sum(axis=0) / mass
    tensor = np.zeros((3, 3))
    for shape, m, c in zip(shapes, masses, centres, strict=True):
        d = c - com
        tensor += _shape_inertia(shape, float(m)) + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    return Inertial(mass, _t(com), _rows(tensor))


def _colour(link: str) -> tuple[float, float, float, float]:
    if link.startswith("torso"):
        return _COLOURS["torso"]
    if "finger" in link or "gripper" in link:
        return _COLOURS["gripper"]
    return _COLOURS["arm"]


def _finger_pad(joint: JointFact, spec: RobotSpec) -> Shape:
    """A finger's pad, placed so the two pads' inner faces meet at the gripper's y = 0 when
    both finger joints are 0 (so the opening is the finger1 - finger2 joint difference)."""
    pad = spec.geometry.finger_pad
    towards_centre = -math.copysign(1.0, joint.xyz[1])
    y = -joint.xyz[1] - towards_centre * pad.thickness / 2.0
    centre = (pad.middle, y, -joint.xyz[2])
    half = ((pad.end - pad.start) / 2.0, pad.thickness / 2.0, pad.height / 2.0)
    return _box(f"{joint.child}_pad", centre, half, _COLOURS["pad"], surface="pad")


def _wheels(spec: RobotSpec) -> list[Shape]:
    shapes = []
    half_width = spec.geometry.wheel_width / 2.0
    for index, wheel in enumerate(spec.facts.wheels, start=1):
        x, y, z = wheel.axle
        shapes.append(_segment(f"wheel{index}", "cylinder", (x, y - half_width, z),
                               (x, y + half_width, z), z, _COLOURS["wheel"]))
    return shapes


def _camera_housings(spec: RobotSpec, link: str) -> list[Shape]:
    shapes = []
    for camera in spec.cameras:
        if camera.mount != link:
            continue
        axes = camera.optical.rotation
        centre = np.asarray(camera.optical.xyz) + axes @ np.array([0.0, 0.0, -camera.housing[2]])
        shapes.append(_box(f"{camera.name}_housing", centre, camera.housing, _COLOURS["camera"],
                           rotation=axes))
    return shapes


def _link(name: str, spec: RobotSpec) -> Link:
    facts, geometry = spec.facts, spec.geometry
    shapes: list[Shape] = []
    if name == facts.base_link:
        shapes += [_box(f"{name}_box{i}", b.center, b.half, _COLOURS["base"])
                   for i, b in enumerate(geometry.boxes.get(name, ()), start=1)]
        shapes += _wheels(spec)
    else:
        rgba = _colour(name)
        shapes += [_box(f"{name}_box{i}", b.center, b.half, rgba)
                   for i, b in enumerate(geometry.boxes.get(name, ()), start=1)]
        if name in geometry.bones:
            (child,) = facts.children(name)
            shapes.append(_segment(f"{name}_bone", "capsule", (0.0, 0.0, 0.0), child.xyz,
                                   geometry.bones[name], rgba))
    parent_joint = next((j for j in facts.joints if j.child == name), None)
    if parent_joint is not None and parent_joint.type == "prismatic":
        shapes.append(_finger_pad(parent_joint, spec))
    shapes += _camera_housings(spec, name)
    mass = facts.masses.get(name)
    if mass is not None and not shapes:
        raise RobotFileError(spec.path, "geometry",
                             f"link '{name}' has a mass but no shape to spread it over")
    inertial = _inertial(tuple(shapes), mass) if mass is not None else None
    return Link(name, tuple(shapes), inertial)


def describe(spec: RobotSpec) -> RobotDescription:
    """The neutral description of the robot `spec` (facts + robot.yaml).

    Raises:
        RobotFileError: a link with a mass has no shape.
    """
    frames = (*spec.contact_frames, *(camera.optical for camera in spec.cameras))
    cameras = tuple(Camera(c.name, c.optical, c.fovy_deg) for c in spec.cameras)
    widest = (max(c.width for c in spec.cameras), max(c.height for c in spec.cameras))
    return RobotDescription(
        robot=spec.robot,
        base_link=spec.base_link,
        links=tuple(_link(name, spec) for name in spec.facts.links),
        joints=spec.facts.joints,
        frames=frames,
        cameras=cameras,
        pad_friction=spec.geometry.finger_pad.friction,
        max_image=widest,
        home=dict(spec.home),
        control=spec.control,
        grippers={gripper.group: gripper.fingers for gripper in spec.grippers.values()},
    )
