"""Fixtures as MJCF elements: a body mounted on the table whose moving part rides on a hinge
(screw cap) or a spring-loaded slide (push button), and a cup with free beads in it.

Names: the mounted body is `<id>`, its moving part the body `<id>/<part>` on the joint
`<id>/<part>/hinge` or `<id>/<part>/slide`; geoms keep the library's `<id>/<part>` names. Beads
are free bodies `<id>/bead<k>` with geoms `<id>/bead/<k>` (`bead_body`, `bead_geom`).
"""

import xml.etree.ElementTree as ET

from maniskill.sim.objects.fixture_spec import BeadsSpec, PushButtonSpec, ScrewCapSpec
from maniskill.sim.objects.object_mjcf import (
    fmt,
    geom_element,
    geom_names,
    inertial_element,
    yaw_quat,
)
from maniskill.sim.objects.object_spec import ObjectSpec


def joint_name(ident: str, spec: ObjectSpec) -> str:
    """The name of the moving part's joint of mounted fixture `ident`.

    Raises:
        ValueError: `spec` has no screw cap or push button.
    """
    fixture = spec.fixture
    if isinstance(fixture, ScrewCapSpec):
        return f"{ident}/{fixture.part}/hinge"
    if isinstance(fixture, PushButtonSpec):
        return f"{ident}/{fixture.part}/slide"
    raise ValueError(f"'{spec.name}' has no moving part")


#: The beads' contact: a time constant of two physics steps (MuJoCo's stiffest stable), not
#: the default 20 ms. At the default a bead poured from 15 cm (1.7 m/s, 3.4 mm a step) sank
#: through the box's 5 mm floor and came out under it, lifting the box (the pour scene,
#: seed 0: 5 of 10 beads under the floor).
BEAD_SOLREF = "0.004 1"


def bead_body(ident: str, k: int) -> str:
    """The body name of bead `k` of bead cup `ident`."""
    return f"{ident}/bead{k}"


def bead_geom(ident: str, k: int) -> str:
    """The geom name of bead `k` of bead cup `ident`."""
    return f"{ident}/bead/{k}"


def mounted_exclude(spec: ObjectSpec, ident: str) -> ET.Element:
    """The `<exclude>` (for the world's `<contact>` section) that keeps a mounted fixture's
    moving part from touching its own base: only the joint guides it."""
    fixture = spec.fixture
    assert isinstance(fixture, ScrewCapSpec | PushButtonSpec)
    return ET.Element("exclude", body1=ident, body2=f"{ident}/{fixture.part}")


def mounted_element(spec: ObjectSpec, ident: str, position: tuple[float, float, float],
                    yaw: float) -> ET.Element:
    """The fixed body of a screw cap or push button fixture, its moving part on its joint."""
    fixture = spec.fixture
    assert isinstance(fixture, ScrewCapSpec | PushButtonSpec)
    names = dict(zip(spec.primitives, geom_names(ident, spec.primitives), strict=True))
    still = tuple(p for p in spec.primitives if p.part != fixture.part)
    moving = tuple(p for p in spec.primitives if p.part == fixture.part)
    body = ET.Element("body", name=ident, pos=fmt(position), quat=fmt(yaw_quat(yaw)))
    inertial_element(body, still, spec.mass - fixture.part_mass)
    for p in still:
        geom_element(body, names[p], p, spec.friction)
    part = ET.SubElement(body, "body", name=f"{ident}/{fixture.part}")
    if isinstance(fixture, ScrewCapSpec):
        ET.SubElement(part, "joint", name=joint_name(ident, spec), type="hinge", axis="0 0 1",
                      range="0 6.283185", frictionloss=f"{fixture.frictionloss:.6g}",
                      damping=f"{fixture.damping:.6g}", armature=f"{fixture.armature:.6g}")
    else:
        springref = -fixture.preload / fixture.stiffness
        ET.SubElement(part, "joint", name=joint_name(ident, spec), type="slide", axis="0 0 -1",
                      range=f"0 {fixture.travel:.6g}", stiffness=f"{fixture.stiffness:.6g}",
                      springref=f"{springref:.6g}", damping=f"{fixture.damping:.6g}",
                      solreflimit="0.004 1")
    inertial_element(part, moving, fixture.part_mass)
    for p in moving:
        geom_element(part, names[p], p, spec.friction)
    return body


def bead_elements(spec: ObjectSpec, ident: str, position: tuple[float, float, float],
                  yaw: float) -> list[ET.Element]:
    """The free bead bodies of bead cup `ident` (frame at `position` [m], turned `yaw`
    [rad]), lying on its floor."""
    beads = spec.fixture
    assert isinstance(beads, BeadsSpec)
    w, _, _, z = yaw_quat(yaw)
    c, s = w * w - z * z, 2.0 * w * z
    elements = []
    for k, (x, y, h) in enumerate(beads.positions):
        at = (position[0] + c * x - s * y, position[1] + s * x + c * y, position[2] + h)
        body = ET.Element("body", name=bead_body(ident, k), pos=fmt(at))
        ET.SubElement(body, "freejoint", name=f"{bead_body(ident, k)}/free")
        inertia = 0.4 * beads.mass * beads.radius ** 2
        ET.SubElement(body, "inertial", pos="0 0 0", mass=f"{beads.mass:.6g}",
                      diaginertia=fmt((inertia, inertia, inertia)))
        ET.SubElement(body, "geom", name=bead_geom(ident, k), type="sphere",
                      size=f"{beads.radius:.6g}", rgba=fmt(beads.rgba), contype="1",
                      conaffinity="1", condim="4",
                      friction=fmt((spec.friction, 0.005, 0.0001)), solref=BEAD_SOLREF)
        elements.append(body)
    return elements
