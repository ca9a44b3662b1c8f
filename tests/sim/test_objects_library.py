"""The object library: 30 instances over the paper's 8 groups, with kappa and named parts."""

from collections import Counter
from pathlib import Path

import pytest

from maniskill.sim.objects.object_library import (
    LIBRARY_DIR,
    load_object_library,
    read_object_library,
)
from maniskill.sim.objects.object_spec import GROUPS, RIGIDITIES, SHAPES, SIZES
from maniskill.sim.scene_errors import SceneFileError, UnknownObjectError


def test_thirty_instances_over_the_eight_groups() -> None:
    library = load_object_library()
    counts = Counter(spec.group for spec in library if spec.group in GROUPS)
    assert sum(counts.values()) == 30
    assert set(counts) == set(GROUPS)
    assert min(counts.values()) >= 3


def test_every_instance_has_metadata() -> None:
    for spec in load_object_library():
        assert spec.kappa.rigidity in RIGIDITIES
        assert spec.kappa.size in SIZES
        assert spec.kappa.shape in SHAPES
        assert spec.parts and spec.description
        assert 0.005 <= spec.mass <= 0.5, spec.name
        assert 0.3 <= spec.friction <= 1.5, spec.name


def test_groups_vary_in_size_and_colour() -> None:
    library = load_object_library()
    for group in GROUPS:
        specs = library.group(group)
        assert len({s.colour for s in specs}) >= 2, group
        assert len({round(s.height, 3) for s in specs} | {s.footprint for s in specs}) >= 2


def test_named_parts_the_paper_asks_for() -> None:
    library = load_object_library()
    assert "head" in library.get("penguin").parts
    assert {"yellow_part", "green_part", "red_part"} <= set(library.get("lego_tower").parts)
    assert {"long_arm", "short_arm"} <= set(library.get("allen_key").parts)
    assert {"handle", "shaft", "tip"} <= set(library.get("red_screwdriver").parts)
    assert "handle" in library.get("white_mug").parts


def test_deformables_are_really_deformable() -> None:
    library = load_object_library()
    bodies = Counter(spec.body for spec in library.group("cable_towel"))
    assert bodies["cable"] >= 1 and bodies["cloth"] == 1


def test_concave_objects_are_built_from_many_convex_pieces() -> None:
    for spec in load_object_library():
        if spec.kappa.shape == "concave" or spec.group == "cone":
            assert len(spec.primitives) >= 5, spec.name


def test_unknown_object_lists_the_known_ones() -> None:
    with pytest.raises(UnknownObjectError, match=r"unknown object 'red_leggo'; known: "
                                                 r"allen_key, bead_cup, black_cup, .*"):
        load_object_library().get("red_leggo")


def _library(tmp_path: Path, text: str) -> Path:
    (tmp_path / "colours.yaml").write_text((LIBRARY_DIR / "colours.yaml").read_text())
    (tmp_path / "things.yaml").write_text(text)
    return tmp_path


GOOD = """objects:
  thing:
    group: lego
    kappa: {rigidity: rigid, size: small, shape: box}
    colour: red
    description: a thing
    mass: 0.02
    friction: 0.6
    shape: {kind: box, length: 0.1, width: 0.1, height: 0.05, wall: 0.005}
"""


def test_a_good_file_reads(tmp_path: Path) -> None:
    library = read_object_library(_library(tmp_path, GOOD))
    assert library.names == ("thing",)


@pytest.mark.parametrize(("old", "new", "message"), [
    ("colour: red", "colour: scarlet",
     "field 'objects.thing.colour': 'scarlet' is not one of: beige, black, blue, brown, "
     "dark_grey, green, grey, light_blue, orange, pink, purple, red, silver, white, yellow"),
    ("    mass: 0.02\n", "",
     "field 'objects.thing.mass': missing (present here: group, kappa, colour, description, "
     "friction, shape)"),
    ("group: lego", "group: robots",
     "field 'objects.thing.group': 'robots' is not one of: bottle_cup, bowl, cable_towel, "
     "cone, container, fixture, lego, pen, tool, toy"),
    ("kind: box", "kind: torus",
     "field 'objects.thing.shape.kind': 'torus' is not one of: bottle, bowl, box, compound, "
     "cone, cup, lego, pen"),
    ("friction: 0.6", "friction: 3",
     "field 'objects.thing.friction': sliding friction above 1.5 is unphysical, got 3.0"),
])
def test_bad_library_entries(tmp_path: Path, old: str, new: str, message: str) -> None:
    folder = _library(tmp_path, GOOD.replace(old, new))
    with pytest.raises(SceneFileError) as caught:
        read_object_library(folder)
    assert str(caught.value) == f"{folder / 'things.yaml'}: {message}"


def test_objects_clear_the_grippers_at_home() -> None:
    """The home finger pads hang about 0.13 m over the table: anything taller would touch
    them where a layout puts it under a gripper."""
    for spec in load_object_library():
        assert spec.height < 0.12, (spec.name, spec.height)
