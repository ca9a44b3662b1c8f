"""The object library: every instance the scenes may name, read from `library/*.yaml`.

`library/colours.yaml` names the colours; every other file holds one group's instances
under `objects:`. `load_object_library()` reads them once per process.
"""

import functools
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

from maniskill.sim.objects.fixture_spec import BeadsSpec, FixtureSpec
from maniskill.sim.objects.fixture_yaml import read_fixture
from maniskill.sim.objects.object_spec import (
    FIXTURE_GROUPS,
    GROUPS,
    RIGIDITIES,
    SHAPES,
    SIZES,
    TARGET_GROUPS,
    CableSpec,
    ClothSpec,
    Kappa,
    ObjectSpec,
    Primitive,
)
from maniskill.sim.objects.shape_kinds import SHAPE_KINDS, Palette, colour_of
from maniskill.sim.scene_errors import SceneFileError, UnknownObjectError
from maniskill.sim.scene_yaml import SceneYaml

LIBRARY_DIR = Path(__file__).resolve().parent / "library"
_FIELDS = ("group", "kappa", "colour", "description", "mass", "friction", "shape", "cable",
           "cloth", "fixture")
_ALL_GROUPS = GROUPS + TARGET_GROUPS + FIXTURE_GROUPS
_BODIES = ("shape", "cable", "cloth")


@dataclass(frozen=True)
class ObjectLibrary:
    """The instances by name, and the files they came from."""

    objects: Mapping[str, ObjectSpec]
    sources: Mapping[str, Path]

    def __iter__(self) -> Iterator[ObjectSpec]:
        return iter(self.objects.values())

    def __len__(self) -> int:
        return len(self.objects)

    @property
    def names(self) -> tuple[str, ...]:
        """Every instance name, in file order."""
        return tuple(self.objects)

    def get(self, name: str) -> ObjectSpec:
        """The instance `name`.

        Raises:
            UnknownObjectError: no such instance (the known ones listed).
        """
        if name not in self.objects:
            raise UnknownObjectError(name, self.objects)
        return self.objects[name]

    def group(self, group: str) -> tuple[ObjectSpec, ...]:
        """The instances of `group`.

        Raises:
            UnknownObjectError: not a group of the library.
        """
        if group not in _ALL_GROUPS:
            raise UnknownObjectError(group, _ALL_GROUPS, kind="object group")
        return tuple(spec for spec in self if spec.group == group)


def _palette(path: Path) -> Palette:
    root = SceneYaml.load(path)
    palette = {}
    for name, node in root["colours"].items():
        rgba = node.vector(4)
        if not all(0.0 <= c <= 1.0 for c in rgba):
            raise node.fail(f"rgba values must lie in 0..1, got {list(rgba)}")
        palette[name] = (rgba[0], rgba[1], rgba[2], rgba[3])
    return palette


def _cable(node: SceneYaml, rgba: tuple[float, float, float, float],
           palette: Palette) -> tuple[CableSpec, list[Primitive]]:
    node.only(("length", "radius", "segments", "stiffness", "damping", "plug"))
    spec = CableSpec(node["length"].positive(), node["radius"].positive(),
                     node["segments"].integer(), node["stiffness"].positive(),
                     node["damping"].positive())
    if spec.segments < 4:
        raise node["segments"].fail(f"a cable needs at least 4 segments, got {spec.segments}")
    plug = colour_of(node["plug"], palette)
    step = spec.length / spec.segments
    along_x = (0.7071067811865476, 0.0, 0.7071067811865476, 0.0)
    prims = [Primitive("cable", "capsule", (spec.radius, step / 2),
                       (-spec.length / 2 + (k + 0.5) * step, 0.0, spec.radius), along_x, rgba)
             for k in range(spec.segments)]
    plug_size = (0.012, 0.008, 0.005)
    for part, x in (("plug_a", -spec.length / 2), ("plug_b", spec.length / 2)):
        sign = 1.0 if x > 0 else -1.0
        prims.append(Primitive(part, "box", plug_size, (x + sign * plug_size[0], 0.0, 0.005),
                               (1.0, 0.0, 0.0, 0.0), plug))
    return spec, prims


def _cloth(node: SceneYaml, rgba: tuple[float, float, float, float]
           ) -> tuple[ClothSpec, list[Primitive]]:
    node.only(("count", "spacing", "radius"))
    spec = ClothSpec(node["count"].integer(), node["spacing"].positive(),
                     node["radius"].positive())
    if not 3 <= spec.count <= 12:
        raise node["count"].fail(f"expected 3..12 vertices a side (cloth is slow on CPU), "
                                 f"got {spec.count}")
    half = (spec.count - 1) * spec.spacing / 2 + spec.radius
    sheet = Primitive("cloth", "box", (half, half, spec.radius), (0.0, 0.0, spec.radius),
                      (1.0, 0.0, 0.0, 0.0), rgba)
    return spec, [sheet]


def _object(name: str, node: SceneYaml, palette: Palette) -> ObjectSpec:
    node.only(_FIELDS)
    kappa_node = node["kappa"]
    kappa_node.only(("rigidity", "size", "shape"))
    kappa = Kappa(kappa_node["rigidity"].choice(RIGIDITIES), kappa_node["size"].choice(SIZES),
                  kappa_node["shape"].choice(SHAPES))
    colour = node["colour"].choice(palette)
    rgba = palette[colour]
    given = [key for key in _BODIES if node.has(key)]
    if len(given) != 1:
        raise node.fail(f"needs exactly one of: {', '.join(_BODIES)} (has: "
                        f"{', '.join(given) or 'none'})")
    cable = cloth = None
    if given[0] == "shape":
        shape = node["shape"]
        kind = shape["kind"].choice(SHAPE_KINDS)
        primitives = SHAPE_KINDS[kind](shape, rgba, palette)
        body = "rigid"
    elif given[0] == "cable":
        cable, primitives = _cable(node["cable"], rgba, palette)
        body = "cable"
    else:
        cloth, primitives = _cloth(node["cloth"], rgba)
        body = "cloth"
    if not primitives:
        raise node[given[0]].fail("has no geometry")
    for part in dict.fromkeys(p.part for p in primitives):
        if not part.replace("_", "").isalnum():
            raise node[given[0]].fail(f"part name '{part}' must be letters, digits and '_'")
    friction = node["friction"].positive()
    if friction > 1.5:
        raise node["friction"].fail(f"sliding friction above 1.5 is unphysical, got {friction}")
    fixture: FixtureSpec | None = None
    if node.has("fixture"):
        if body != "rigid":
            raise node["fixture"].fail(f"only rigid shapes take a fixture, not a {body}")
        fixture = read_fixture(node["fixture"], primitives, palette)
        if not isinstance(fixture, BeadsSpec):
            body = "mounted"
    return ObjectSpec(name=name, group=node["group"].choice(_ALL_GROUPS),
                      kappa=kappa, colour=colour, description=node["description"].text(),
                      mass=node["mass"].positive(), friction=friction, body=body,
                      primitives=tuple(primitives), cable=cable, cloth=cloth, fixture=fixture)


def read_object_library(directory: Path = LIBRARY_DIR) -> ObjectLibrary:
    """Reads `directory/colours.yaml` and every other `*.yaml` there.

    Raises:
        SceneFileError: a file is malformed, a field is missing or invalid, or a name is
            defined twice (the file and field named).
    """
    palette = _palette(directory / "colours.yaml")
    objects: dict[str, ObjectSpec] = {}
    sources: dict[str, Path] = {}
    for path in sorted(directory.glob("*.yaml")):
        if path.name == "colours.yaml":
            continue
        root = SceneYaml.load(path)
        root.only(("objects",))
        for name, node in root["objects"].items():
            if name in objects:
                raise SceneFileError(path, node.field, f"'{name}' is already defined in "
                                     f"{sources[name]}")
            if not name.replace("_", "").isalnum():
                raise node.fail("object names are letters, digits and '_'")
            objects[name] = _object(name, node, palette)
            sources[name] = path
    return ObjectLibrary(objects, sources)


@functools.lru_cache(maxsize=1)
def load_object_library() -> ObjectLibrary:
    """The shipped library (read once per process).

    Raises:
        SceneFileError: as `read_object_library`.
    """
    return read_object_library()
