"""Seeded layouts: deterministic, inside the reach map, each task doable by one arm, room for
the hand between objects, never interpenetrating."""

import numpy as np
import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.reach_map import default_reach_map
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_layout import (
    HAND_CLEARANCE,
    MARGIN,
    PlacementBand,
    carried_pairs,
    footprint_corners,
    hand_room,
    lay_out,
    rectangles_overlap,
)
from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names
from tests.sim.scene_helpers import penetrations

SEEDS = range(40)


@pytest.mark.parametrize("name", scene_names())
def test_layouts_keep_every_rule_over_many_seeds(name: str) -> None:
    library = load_object_library()
    spec = load_scene_spec(find_scene(name))
    band, reach = PlacementBand(), default_reach_map()
    pairs = carried_pairs(spec.success)
    targets_only = {t for _, t in pairs} - {o for o, _ in pairs}
    for seed in SEEDS:
        layout = lay_out(spec, seed)
        poses = {p.id: p for p in layout.poses}
        for pose in layout.poses:
            assert band.contains(pose.x, pose.y)
            if pose.id in targets_only:
                assert reach.carried_to(pose.x, pose.y), (seed, pose.id)
            elif not pose.fixed:
                assert reach.grasped_from(pose.x, pose.y) & reach.carried_to(pose.x, pose.y), (
                    seed, pose.id)
        for thing, target in pairs:
            o, t = poses[thing], poses[target]
            if o.fixed and t.fixed:
                continue  # the scene file's choice, each reached (tabletop's cup and box)
            lifted = reach.grasped_from(o.x, o.y) & reach.carried_to(o.x, o.y)
            assert lifted & reach.carried_to(t.x, t.y), (seed, thing)
        for i, a in enumerate(layout.poses):
            spec_a = library.get(a.object)
            plain_a = footprint_corners(spec_a, a.x, a.y, a.yaw, margin=0.0)
            room_a = hand_room(spec_a, a.x, a.y, a.yaw, reach.hand_width, reach.hand_thickness)
            for b in layout.poses[:i]:
                if a.fixed and b.fixed:
                    continue
                spec_b = library.get(b.object)
                plain_b = footprint_corners(spec_b, b.x, b.y, b.yaw, margin=0.0)
                room_b = hand_room(spec_b, b.x, b.y, b.yaw, reach.hand_width,
                                   reach.hand_thickness)
                for room in room_a:
                    assert not rectangles_overlap(room, plain_b), (seed, a.id, b.id)
                for room in room_b:
                    assert not rectangles_overlap(plain_a, room), (seed, a.id, b.id)


def test_the_pairs_come_from_the_success_predicates_sequences_included() -> None:
    spec = load_scene_spec(find_scene("long_horizon_task_c"))
    # The bricks end in the cup, then in the box: the cup is poured over the box.
    assert carried_pairs(spec.success) == {
        ("yellow_lego", "black_cup"), ("blue_lego", "black_cup"), ("red_lego", "red_bowl"),
        ("yellow_lego", "brown_box"), ("blue_lego", "brown_box"), ("red_bowl", "brown_box"),
        ("black_cup", "brown_box")}


def test_the_hand_needs_room_across_a_thin_objects_middle_only() -> None:
    pen = load_object_library().get("yellow_pencil")
    x0, x1, y0, y1 = pen.footprint
    plain, window = hand_room(pen, 0.0, 0.0, 0.0, 0.14, 0.044)
    size = np.ptp(window, axis=0)
    long, narrow = max(x1 - x0, y1 - y0), min(x1 - x0, y1 - y0)
    # Across: the hand's 14 cm and the check's clearance each side; along: half of it, at
    # the middle.
    assert sorted(size) == pytest.approx(sorted([0.14 + 2 * HAND_CLEARANCE, 0.07]))
    assert long > 0.07 and narrow < 0.011
    assert sorted(np.ptp(plain, axis=0)) == pytest.approx(sorted([long + 2 * MARGIN,
                                                                  narrow + 2 * MARGIN]))
    box = load_object_library().get("brown_box")  # 18 x 14 cm
    x0, x1, y0, y1 = box.footprint
    plain, window = hand_room(box, 0.0, 0.0, 0.0, 0.14, 0.044)
    wide = min(x1 - x0, y1 - y0)  # wider than the hand: the plain margin across
    assert sorted(np.ptp(window, axis=0)) == pytest.approx(sorted([0.07, wide + 2 * MARGIN]))


def test_a_brick_shorter_than_the_hand_is_thick_keeps_the_hands_thickness_along_it() -> None:
    brick = load_object_library().get("yellow_lego")  # a 2x2 Duplo brick, 32 mm square
    x0, x1, y0, y1 = brick.footprint
    _, *windows = hand_room(brick, 0.0, 0.0, 0.0, 0.14, 0.044)
    side = x1 - x0
    assert side == pytest.approx(y1 - y0) and side < 0.044
    # Square: closed across either side, a window for each (a cross).
    assert [np.ptp(w, axis=0) for w in windows] == [
        pytest.approx([0.14 + 2 * HAND_CLEARANCE, 0.044 + 2 * HAND_CLEARANCE]),
        pytest.approx([0.044 + 2 * HAND_CLEARANCE, 0.14 + 2 * HAND_CLEARANCE])]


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


def test_a_pick_and_place_never_has_its_object_and_target_on_opposite_sides() -> None:
    spec = load_scene_spec(find_scene("pick_place_bowl"))
    for seed in range(17):
        layout = lay_out(spec, seed)
        box = layout.pose("brown_box")
        for bowl in ("red_bowl", "white_bowl", "green_bowl", "blue_bowl"):
            pose = layout.pose(bowl)
            # Neither arm reaches far across the middle line (at most about 10 cm).
            assert not (pose.y > 0.14 and box.y < -0.14), (seed, bowl)
            assert not (pose.y < -0.14 and box.y > 0.14), (seed, bowl)
