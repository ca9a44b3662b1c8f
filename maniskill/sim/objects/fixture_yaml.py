"""Reading an object's `fixture:` node from the library YAML into a fixture record.

```yaml
fixture: {kind: screw_cap, part: cap, part_mass: 0.01, unscrew_angle: 90,   # [deg]
          frictionloss: 0.03, damping: 0.002, armature: 0.0001}
fixture: {kind: push_button, part: cap, part_mass: 0.01, travel: 0.006, pressed_depth: 0.003,
          stiffness: 300, preload: 1.0, damping: 0.5}
fixture: {kind: beads, count: 10, radius: 0.007, mass: 0.002, colour: red}
```
"""

import math

from maniskill.sim.objects.fixture_spec import (
    FIXTURE_KINDS,
    MAX_UNSCREW_ANGLE_DEG,
    BeadsSpec,
    FixtureSpec,
    PushButtonSpec,
    ScrewCapSpec,
)
from maniskill.sim.objects.object_spec import Primitive
from maniskill.sim.objects.shape_kinds import Palette, colour_of
from maniskill.sim.scene_yaml import SceneYaml

#: Beads keep this gap [m] from each other and from the cup's wall at start.
BEAD_GAP = 0.001


def _part(node: SceneYaml, primitives: list[Primitive]) -> str:
    parts = tuple(dict.fromkeys(p.part for p in primitives))
    part = node["part"].choice(parts)
    if len(parts) < 2:
        raise node["part"].fail("the moving part needs other parts to be mounted on")
    return part


def _screw_cap(node: SceneYaml, primitives: list[Primitive]) -> ScrewCapSpec:
    node.only(("kind", "part", "part_mass", "unscrew_angle", "frictionloss", "damping",
               "armature"))
    angle = node["unscrew_angle"].positive()
    if angle > MAX_UNSCREW_ANGLE_DEG:
        raise node["unscrew_angle"].fail(f"{angle:g} deg is more than one wrist turn reaches "
                                         f"without regrasping (at most "
                                         f"{MAX_UNSCREW_ANGLE_DEG:g} deg)")
    return ScrewCapSpec(_part(node, primitives), node["part_mass"].positive(),
                        math.radians(angle), node["frictionloss"].positive(),
                        node["damping"].positive(), node.get("armature", 1e-4).positive())


def _push_button(node: SceneYaml, primitives: list[Primitive]) -> PushButtonSpec:
    node.only(("kind", "part", "part_mass", "travel", "pressed_depth", "stiffness", "preload",
               "damping"))
    travel, depth = node["travel"].positive(), node["pressed_depth"].positive()
    if depth >= travel:
        raise node["pressed_depth"].fail(f"{depth:g} m must be less than the travel "
                                         f"{travel:g} m, or the button can never be pressed")
    return PushButtonSpec(_part(node, primitives), node["part_mass"].positive(), travel, depth,
                          node["stiffness"].positive(), node["preload"].positive(),
                          node["damping"].positive())


def _cup_floor(node: SceneYaml, primitives: list[Primitive]) -> tuple[float, float]:
    """(height of the cup's inner floor, inner radius) [m] from its `bottom` disc."""
    bottoms = [p for p in primitives if p.part == "bottom" and p.type == "cylinder"]
    if len(bottoms) != 1 or not any(p.part == "wall" for p in primitives):
        raise node.fail("beads need a cup or bowl: a 'bottom' disc and a 'wall'")
    disc = bottoms[0]
    thickness = 2.0 * disc.size[1]
    return disc.pos[2] + disc.size[1], disc.size[0] - thickness


def _bead_positions(node: SceneYaml, count: int, radius: float, floor: float,
                    inner: float) -> tuple[tuple[float, float, float], ...]:
    """Rings of beads from the wall inwards, one layer on the floor."""
    pitch = 2.0 * radius + BEAD_GAP
    positions: list[tuple[float, float, float]] = []
    ring = inner - radius - BEAD_GAP
    z = floor + radius + 0.5 * BEAD_GAP
    while len(positions) < count and ring >= 0.0:
        room = 1 if ring < pitch / 2 else int(2.0 * math.pi * ring / pitch)
        here = min(room, count - len(positions))
        for k in range(here):
            phi = 2.0 * math.pi * k / here
            positions.append((ring * math.cos(phi), ring * math.sin(phi), z))
        ring -= pitch
    if len(positions) < count:
        raise node["count"].fail(f"{count} beads of radius {radius:g} m do not fit in one "
                                 f"layer on the cup's floor (room for {len(positions)})")
    return tuple(positions)


def _beads(node: SceneYaml, primitives: list[Primitive], palette: Palette) -> BeadsSpec:
    node.only(("kind", "count", "radius", "mass", "colour"))
    count = node["count"].integer()
    if count < 1:
        raise node["count"].fail(f"expected at least one bead, got {count}")
    radius = node["radius"].positive()
    floor, inner = _cup_floor(node, primitives)
    return BeadsSpec(count, radius, node["mass"].positive(), colour_of(node["colour"], palette),
                     _bead_positions(node, count, radius, floor, inner))


def read_fixture(node: SceneYaml, primitives: list[Primitive], palette: Palette
                 ) -> FixtureSpec:
    """The fixture record of `node`, checked against the object's `primitives`.

    Raises:
        SceneFileError: an unknown kind or field, a part the object does not have, an
            unscrew angle over 120 deg, a pressed depth not inside the travel, or beads that
            do not fit (file and field named, valid choices listed).
    """
    kind = node["kind"].choice(FIXTURE_KINDS)
    if kind == "screw_cap":
        return _screw_cap(node, primitives)
    if kind == "push_button":
        return _push_button(node, primitives)
    return _beads(node, primitives, palette)
