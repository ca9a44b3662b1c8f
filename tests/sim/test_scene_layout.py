"""Seeded layouts: deterministic, inside the reachable band, never interpenetrating."""

import numpy as np
import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.reach_map import default_reach_map
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_layout import (
    PlacementBand,
    footprint_corners,
    lay_out,
    rectangles_overlap,
)
from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names
from tests.sim.scene_helpers import penetrations

SEEDS = range(200)


@pytest.mark.parametrize("name", scene_names())
def test_layouts_never_overlap_over_many_seeds(name: str) -> None:
    library = load_object_library()
    spec = load_scene_spec(find_scene(name))
    band, reach = PlacementBand(), default_reach_map()
    for seed in SEEDS:
        layout = lay_out(spec, seed)
        corners = [footprint_corners(library.get(p.object), p.x, p.y, p.yaw)
                   for p in layout.poses]
        for i in range(len(corners)):
            pose = layout.poses[i]
            assert band.contains(pose.x, pose.y) and reach.reaches(pose.x, pose.y)
            for j in range(i):
                assert not rectangles_overlap(corners[i], corners[j]), (seed, i, j)


@pytest.mark.parametrize("name", scene_names())
def test_built_worlds_start_without_interpenetration(name: str) -> None:
    spec = load_scene_spec(find_scene(name))
    for seed in range(0, 200, 25):
        scene = build_scene(spec, seed)
        assert penetrations(scene) == [], (name, seed)


def test_same_seed_same_world_other_seed_other_layout() -> None:
    spec = load_scene_spec(find_scene("tabletop"))
    first, again, other = build_scene(spec, 7), build_scene(spec, 7), build_scene(spec, 8)
    assert first.layout == again.layout
    assert first.xml == again.xml
    assert first.layout != other.layout


def test_fixed_positions_are_kept() -> None:
    layout = lay_out(load_scene_spec(find_scene("tabletop")), 3)
    box = layout.pose("brown_box")
    assert (box.x, box.y, box.yaw, box.fixed) == (0.45, -0.22, 0.0, True)


def test_the_reach_map_covers_the_band_docs_robot_md_gives() -> None:
    reach = default_reach_map()
    for x in np.linspace(0.30, 0.55, 6):
        for y in np.linspace(0.10, 0.40, 4):
            assert "left" in reach.sides_reaching(x, y), (x, y)
            assert "right" in reach.sides_reaching(x, -y), (x, -y)
    assert not reach.reaches(0.80, 0.0)
    assert not reach.reaches(0.45, 0.75)
