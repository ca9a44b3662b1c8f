"""Library objects as MJCF elements: a free body per rigid object, a capsule chain per
cable, a flexcomp per cloth.

Geoms are named `<id>/<part>` (or `<id>/<part>/<k>` when a part has several), collide
with everything (contype = conaffinity = 1, overriding the robot file's default class),
have torsional friction (condim 4) and the instance's sliding friction. Inertias are
MuJoCo's own for the geoms (a standalone compile at unit density), scaled to the mass, and
written as explicit `<inertial>` elements, because the robot file turns
`inertiafromgeom` off for the whole model.
"""

import functools
import math
import xml.etree.ElementTree as ET
from collections import Counter

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np

from maniskill.sim.objects.object_spec import ObjectSpec, Primitive

#: MuJoCo's rolling and torsional friction of every object geom.
TORSION = 0.005
ROLLING = 0.0001


def fmt(values: tuple[float, ...] | list[float] | np.ndarray) -> str:
    """Numbers as MJCF text (6 significant digits, space-separated)."""
    return " ".join(f"{float(v):.6g}" for v in values)


def geom_names(ident: str, primitives: tuple[Primitive, ...]) -> list[str]:
    """The geom names of `primitives` inside instance `ident`."""
    counts = Counter(p.part for p in primitives)
    seen: Counter[str] = Counter()
    names = []
    for p in primitives:
        if counts[p.part] == 1:
            names.append(f"{ident}/{p.part}")
        else:
            names.append(f"{ident}/{p.part}/{seen[p.part]}")
            seen[p.part] += 1
    return names


def geom_element(parent: ET.Element, name: str, p: Primitive, friction: float,
          offset: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
    """Appends `p` to `parent` as geom `name` (colliding with everything, condim 4, sliding
    `friction`), shifted by -`offset` [m]."""
    pos = np.array(p.pos) - np.array(offset)
    ET.SubElement(parent, "geom", name=name, type=p.type, size=fmt(p.size), pos=fmt(pos),
                  quat=fmt(p.quat), rgba=fmt(p.rgba), contype="1", conaffinity="1",
                  condim="4", friction=fmt((friction, TORSION, ROLLING)))


@functools.lru_cache(maxsize=256)
def inertial_of(primitives: tuple[Primitive, ...], mass: float
                ) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
    """(centre of mass [m], principal-axes quaternion (w, x, y, z), principal inertia
    [kg m^2]) of `primitives` as one body of uniform density and total `mass` [kg]."""
    root = ET.Element("mujoco")
    ET.SubElement(root, "compiler", inertiafromgeom="true")
    body = ET.SubElement(ET.SubElement(root, "worldbody"), "body", name="probe")
    ET.SubElement(body, "freejoint")
    for k, p in enumerate(primitives):
        ET.SubElement(body, "geom", name=f"g{k}", type=p.type, size=fmt(p.size),
                      pos=fmt(p.pos), quat=fmt(p.quat), density="1")
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    scale = mass / float(model.body_mass[1])
    return (tuple(float(v) for v in model.body_ipos[1]),
            tuple(float(v) for v in model.body_iquat[1]),
            tuple(float(v) * scale for v in model.body_inertia[1]))


def inertial_element(parent: ET.Element, primitives: tuple[Primitive, ...], mass: float,
              offset: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
    """Appends the `<inertial>` of `primitives` (shifted by -`offset` [m]) with `mass` [kg]."""
    shifted = tuple(Primitive(p.part, p.type, p.size,
                              (p.pos[0] - offset[0], p.pos[1] - offset[1],
                               p.pos[2] - offset[2]), p.quat, p.rgba) for p in primitives)
    pos, quat, inertia = inertial_of(shifted, mass)
    ET.SubElement(parent, "inertial", pos=fmt(pos), quat=fmt(quat), mass=f"{mass:.6g}",
                  diaginertia=fmt(inertia))


def yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion (w, x, y, z) of a turn by `yaw` [rad] about z."""
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def object_element(spec: ObjectSpec, ident: str, position: tuple[float, float, float],
                   yaw: float) -> ET.Element:
    """The MJCF element for instance `ident` of `spec`, its frame at `position` [m] in the
    world (base_link) turned by `yaw` [rad] about z: a `<body>` or a `<flexcomp>`."""
    if spec.body == "cloth":
        return _cloth(spec, ident, position, yaw)
    if spec.body == "cable":
        return _cable(spec, ident, position, yaw)
    body = ET.Element("body", name=ident, pos=fmt(position), quat=fmt(yaw_quat(yaw)))
    ET.SubElement(body, "freejoint", name=f"{ident}/free")
    inertial_element(body, spec.primitives, spec.mass)
    for name, p in zip(geom_names(ident, spec.primitives), spec.primitives, strict=True):
        geom_element(body, name, p, spec.friction)
    return body


def _cable(spec: ObjectSpec, ident: str, position: tuple[float, float, float],
           yaw: float) -> ET.Element:
    cable = spec.cable
    assert cable is not None
    names = dict(zip(spec.primitives, geom_names(ident, spec.primitives), strict=True))
    segments = [p for p in spec.primitives if p.part == "cable"]
    plugs = [p for p in spec.primitives if p.part != "cable"]
    step = cable.length / cable.segments
    per_segment = spec.mass / cable.segments
    c, s = math.cos(yaw), math.sin(yaw)
    start = -cable.length / 2
    origin = (position[0] + c * start, position[1] + s * start, position[2])
    root = ET.Element("body", name=ident, pos=fmt(origin), quat=fmt(yaw_quat(yaw)))
    ET.SubElement(root, "freejoint", name=f"{ident}/free")
    parent = root
    for k, segment in enumerate(segments):
        x0 = start + k * step
        body = root if k == 0 else ET.SubElement(parent, "body", name=f"{ident}/seg{k}",
                                                 pos=fmt((step, 0.0, 0.0)))
        if k > 0:
            ET.SubElement(body, "joint", name=f"{ident}/bend{k}", type="ball",
                          stiffness=f"{cable.stiffness:.6g}", damping=f"{cable.damping:.6g}")
        mine = [segment] + [p for p in plugs if (k == 0 and p.pos[0] < 0)
                            or (k == len(segments) - 1 and p.pos[0] > 0)]
        offset = (x0, 0.0, 0.0)
        inertial_element(body, (segment,), per_segment, offset)
        for p in mine:
            geom_element(body, names[p], p, spec.friction, offset)
        parent = body
    return root


def _cloth(spec: ObjectSpec, ident: str, position: tuple[float, float, float],
           yaw: float) -> ET.Element:
    cloth = spec.cloth
    assert cloth is not None
    rgba = spec.primitives[0].rgba
    flex = ET.Element("flexcomp", name=ident, type="grid", dim="2",
                      count=f"{cloth.count} {cloth.count} 1",
                      spacing=fmt((cloth.spacing, cloth.spacing, cloth.spacing)),
                      pos=fmt((position[0], position[1], position[2] + cloth.radius)),
                      euler=fmt((0.0, 0.0, yaw)), radius=f"{cloth.radius:.6g}",
                      mass=f"{spec.mass:.6g}", rgba=fmt(rgba))
    ET.SubElement(flex, "edge", equality="true", damping="0.001")
    ET.SubElement(flex, "contact", condim="3", selfcollide="none", contype="1",
                  conaffinity="1", friction=fmt((spec.friction, TORSION, ROLLING)),
                  solref="0.01 1")
    return flex
