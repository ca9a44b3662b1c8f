"""Shape kinds: a few numbers in the library YAML → the convex primitives of an object.

Concave shapes (cups, bowls, boxes, cones) are rings of thin boxes around a disc, so they
hold things; every kind puts the object's lowest point at z = 0 of its frame. Each
function reads its parameters from a `SceneYaml` node (errors name the file and field)
and returns the primitives with their part names.
"""

import math
from collections.abc import Callable, Mapping

import numpy as np
from scipy.spatial.transform import Rotation

from maniskill.sim.objects.object_spec import PRIMITIVE_TYPES, Primitive
from maniskill.sim.scene_yaml import SceneYaml

Rgba = tuple[float, float, float, float]
Palette = Mapping[str, Rgba]
_IDENTITY = (1.0, 0.0, 0.0, 0.0)
_STUD_PITCH = 0.016  # Duplo scale [m]: twice LEGO's, sized for a parallel-jaw gripper
_BRICK_HEIGHT = 0.0192
_STUD_RADIUS = 0.0047
_STUD_HEIGHT = 0.0045


def _quat(rotation: np.ndarray) -> tuple[float, float, float, float]:
    x, y, z, w = Rotation.from_matrix(rotation).as_quat()
    return float(w), float(x), float(y), float(z)


def _euler_quat(degrees: tuple[float, ...]) -> tuple[float, float, float, float]:
    return _quat(Rotation.from_euler("xyz", degrees, degrees=True).as_matrix())


def _p(part: str, kind: str, size: tuple[float, ...], pos: tuple[float, float, float],
       rgba: Rgba, quat: tuple[float, float, float, float] = _IDENTITY) -> Primitive:
    return Primitive(part, kind, tuple(float(s) for s in size),
                     (float(pos[0]), float(pos[1]), float(pos[2])), quat, rgba)


def colour_of(node: SceneYaml, palette: Palette) -> Rgba:
    """The rgba of a colour name.

    Raises:
        SceneFileError: not a colour of the palette (which are listed).
    """
    return palette[node.choice(palette)]


def ring_wall(part: str, rgba: Rgba, inner_bottom: float, inner_top: float, z0: float,
              z1: float, wall: float, segments: int) -> list[Primitive]:
    """Boxes `wall` [m] thick whose inner faces follow the frustum of inner radii
    `inner_bottom` → `inner_top` [m] from height `z0` to `z1` [m]."""
    slant = np.array([inner_top - inner_bottom, z1 - z0])
    length = float(np.hypot(*slant))
    outer = max(inner_bottom, inner_top) + wall
    half_width = outer * math.tan(math.pi / segments) * 1.02
    boxes = []
    for k in range(segments):
        phi = 2.0 * math.pi * k / segments
        radial = np.array([math.cos(phi), math.sin(phi), 0.0])
        tangent = np.array([-math.sin(phi), math.cos(phi), 0.0])
        along = (slant[0] * radial + np.array([0.0, 0.0, slant[1]])) / length
        normal = np.cross(tangent, along)
        middle = 0.5 * (inner_bottom + inner_top) * radial + [0.0, 0.0, 0.5 * (z0 + z1)]
        centre = middle + 0.5 * wall * normal
        rotation = np.column_stack([normal, tangent, along])
        boxes.append(_p(part, "box", (0.5 * wall, half_width, 0.5 * length),
                        (centre[0], centre[1], centre[2]), rgba, _quat(rotation)))
    return boxes


def cup(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """An open cylinder: `radius`, `height`, `wall` [m], optional `handle` (a colour)."""
    radius, height, wall = (node[k].positive() for k in ("radius", "height", "wall"))
    segments = node.get("segments", 14).integer()
    parts = [_p("bottom", "cylinder", (radius, wall / 2), (0, 0, wall / 2), rgba)]
    parts += ring_wall("wall", rgba, radius - wall, radius - wall, wall, height, wall,
                       segments)
    if node.has("handle"):
        handle = colour_of(node["handle"], palette)
        reach, z_low, z_high = radius + 0.025, 0.25 * height, 0.8 * height
        for z in (z_low, z_high):
            parts.append(_p("handle", "box", (0.0135, 0.006, 0.004),
                            (radius + 0.011, 0, z), handle))
        parts.append(_p("handle", "box", (0.004, 0.006, 0.5 * (z_high - z_low) + 0.004),
                        (reach, 0, 0.5 * (z_low + z_high)), handle))
    return parts


def bottle(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """A closed bottle: body `radius`, `height`; `neck_radius`, `neck_height`; a cap of
    `cap_height` [m] and colour `cap`."""
    radius, height = node["radius"].positive(), node["height"].positive()
    neck_r, neck_h = node["neck_radius"].positive(), node["neck_height"].positive()
    cap_h, cap = node["cap_height"].positive(), colour_of(node["cap"], palette)
    shoulder = 0.25 * radius
    return [
        _p("body", "cylinder", (radius, height / 2), (0, 0, height / 2), rgba),
        _p("shoulder", "cylinder", (0.5 * (radius + neck_r), shoulder / 2),
           (0, 0, height + shoulder / 2), rgba),
        _p("neck", "cylinder", (neck_r, neck_h / 2), (0, 0, height + shoulder + neck_h / 2),
           rgba),
        _p("cap", "cylinder", (neck_r * 1.15, cap_h / 2),
           (0, 0, height + shoulder + neck_h + cap_h / 2), cap),
    ]


def bowl(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """A bowl: inner `top_radius` and `bottom_radius`, `height`, `wall` [m]."""
    top, bottom = node["top_radius"].positive(), node["bottom_radius"].positive()
    height, wall = node["height"].positive(), node["wall"].positive()
    segments = node.get("segments", 16).integer()
    parts = [_p("bottom", "cylinder", (bottom + wall, wall / 2), (0, 0, wall / 2), rgba)]
    parts += ring_wall("wall", rgba, bottom, top, wall, height, wall, segments)
    return parts


def open_box(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """An open box: outer `length` (x), `width` (y), `height`, `wall` [m]."""
    length, width = node["length"].positive(), node["width"].positive()
    height, wall = node["height"].positive(), node["wall"].positive()
    half_h = (height - wall) / 2
    z = wall + half_h
    return [
        _p("bottom", "box", (length / 2, width / 2, wall / 2), (0, 0, wall / 2), rgba),
        _p("wall", "box", (wall / 2, width / 2, half_h), (length / 2 - wall / 2, 0, z), rgba),
        _p("wall", "box", (wall / 2, width / 2, half_h), (-length / 2 + wall / 2, 0, z), rgba),
        _p("wall", "box", (length / 2 - wall, wall / 2, half_h), (0, width / 2 - wall / 2, z),
           rgba),
        _p("wall", "box", (length / 2 - wall, wall / 2, half_h), (0, -width / 2 + wall / 2, z),
           rgba),
    ]


def cone(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """A hollow traffic cone on a square frame (so cones nest): shell outer `radius` at the
    base, `top_radius`, `height`, `wall`; `base` half-side, `base_thickness` [m]."""
    radius, top = node["radius"].positive(), node["top_radius"].positive()
    height, wall = node["height"].positive(), node["wall"].positive()
    side, thick = node["base"].positive(), node["base_thickness"].positive()
    segments = node.get("segments", 14).integer()
    inner, inner_top = radius - wall, top - wall
    split = 0.75 * height
    inner_split = inner + (inner_top - inner) * split / height
    parts = [
        _p("base", "box", (side, (side - radius) / 2, thick / 2),
           (0, (side + radius) / 2, thick / 2), rgba),
        _p("base", "box", (side, (side - radius) / 2, thick / 2),
           (0, -(side + radius) / 2, thick / 2), rgba),
        _p("base", "box", ((side - radius) / 2, radius, thick / 2),
           ((side + radius) / 2, 0, thick / 2), rgba),
        _p("base", "box", ((side - radius) / 2, radius, thick / 2),
           (-(side + radius) / 2, 0, thick / 2), rgba),
    ]
    stripe = colour_of(node["stripe"], palette) if node.has("stripe") else rgba
    parts += ring_wall("body", rgba, inner, inner_split, 0.0, split, wall, segments)
    parts += ring_wall("tip", stripe, inner_split, inner_top, split, height, wall, segments)
    return parts


def pen(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """A pen lying along x: `length`, `radius` [m]; a `cap` (colour) over `cap_length` at
    +x and a conical `tip_length` at -x."""
    length, radius = node["length"].positive(), node["radius"].positive()
    cap_length, tip_length = node["cap_length"].positive(), node["tip_length"].positive()
    cap = colour_of(node["cap"], palette)
    tip = colour_of(node.get("tip", "grey"), palette)
    along_x = _euler_quat((0.0, 90.0, 0.0))
    body = length - cap_length - tip_length
    x0 = -length / 2 + tip_length
    cap_r = radius * 1.12
    return [
        _p("tip", "capsule", (radius * 0.45, tip_length / 2 - radius * 0.45),
           (-length / 2 + tip_length / 2, 0, cap_r), tip, along_x),
        _p("body", "cylinder", (radius, body / 2), (x0 + body / 2, 0, cap_r), rgba, along_x),
        _p("cap", "cylinder", (cap_r, cap_length / 2), (length / 2 - cap_length / 2, 0, cap_r),
           cap, along_x),
    ]


def lego(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """Duplo-scale bricks, each a part: `bricks: [{part, studs: [nx, ny], at: [x, y, level],
    colour, yaw (deg, optional)}]`; x, y in stud pitches (16 mm), level in brick heights."""
    parts: list[Primitive] = []
    for brick in node["bricks"].sequence():
        brick.only(("part", "studs", "at", "colour", "yaw"))
        part = brick["part"].text()
        nx, ny = (int(n.integer()) for n in brick["studs"].sequence(2))
        ax, ay, level = brick["at"].vector(3)
        colour = colour_of(brick["colour"], palette)
        yaw = math.radians(brick.get("yaw", 0.0).number())
        rotation = Rotation.from_euler("z", yaw).as_matrix()
        centre = np.array([ax * _STUD_PITCH, ay * _STUD_PITCH, level * _BRICK_HEIGHT])
        quat = _quat(rotation)
        half = (nx * _STUD_PITCH / 2 - 0.0002, ny * _STUD_PITCH / 2 - 0.0002, _BRICK_HEIGHT / 2)
        body = [*centre, 0, 0, _BRICK_HEIGHT / 2]
        parts.append(_p(part, "box", half, (body[0], body[1], body[2]), colour, quat))
        for i in range(nx):
            for j in range(ny):
                local = np.array([(i - (nx - 1) / 2) * _STUD_PITCH,
                                  (j - (ny - 1) / 2) * _STUD_PITCH,
                                  _BRICK_HEIGHT + _STUD_HEIGHT / 2])
                stud = centre + rotation @ local
                parts.append(_p(part, "cylinder", (_STUD_RADIUS, _STUD_HEIGHT / 2),
                                (stud[0], stud[1], stud[2]), colour))
    return parts


def _primitive(node: SceneYaml, part: str, rgba: Rgba, palette: Palette) -> Primitive:
    node.only(("type", "size", "pos", "euler", "fromto", "colour"))
    kind = node["type"].choice(PRIMITIVE_TYPES)
    colour = colour_of(node["colour"], palette) if node.has("colour") else rgba
    if node.has("fromto"):
        if kind not in ("capsule", "cylinder"):
            raise node["fromto"].fail(f"only capsules and cylinders take 'fromto', not {kind}")
        ends = np.array(node["fromto"].vector(6)).reshape(2, 3)
        axis = ends[1] - ends[0]
        half = float(np.linalg.norm(axis)) / 2
        if half <= 0.0:
            raise node["fromto"].fail("the two ends coincide")
        radius = node["size"].vector(1)[0]
        turn, _ = Rotation.align_vectors([axis / (2 * half)], [[0.0, 0.0, 1.0]])
        middle = ends.mean(axis=0)
        return _p(part, kind, (radius, half), (middle[0], middle[1], middle[2]), colour,
                  _quat(turn.as_matrix()))
    counts = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2, "ellipsoid": 3}
    size = node["size"].vector(counts[kind])
    for i, value in enumerate(size):
        if value <= 0.0:
            raise node["size"].sequence()[i].fail(f"expected a positive size, got {value}")
    pos = node.get("pos", [0.0, 0.0, 0.0]).vector(3)
    quat = _euler_quat(node.get("euler", [0.0, 0.0, 0.0]).vector(3))
    return _p(part, kind, size, (pos[0], pos[1], pos[2]), colour, quat)


def compound(node: SceneYaml, rgba: Rgba, palette: Palette) -> list[Primitive]:
    """Explicit primitives by part: `parts: {name: [{type, size, pos, euler (deg) | fromto,
    colour}]}`, sizes as MuJoCo's."""
    parts = []
    for part, items in node["parts"].items():
        parts += [_primitive(item, part, rgba, palette) for item in items.sequence()]
    return parts


ShapeKind = Callable[[SceneYaml, Rgba, Palette], list[Primitive]]

#: Every shape kind by its YAML name.
SHAPE_KINDS: dict[str, ShapeKind] = {
    "bottle": bottle, "bowl": bowl, "box": open_box, "compound": compound, "cone": cone,
    "cup": cup, "lego": lego, "pen": pen,
}
