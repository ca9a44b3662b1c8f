"""Built worlds: instances map to bodies and geoms, the scene settles, pictures render."""

import struct
import zlib

import numpy as np
import pytest

from maniskill.sim.mujoco_model import MujocoRobot
from maniskill.sim.png_image import png_bytes
from maniskill.sim.scene_builder import TABLE_BODY, build_scene
from maniskill.sim.scene_render import render_overview
from maniskill.sim.scene_spec import find_scene, load_scene_spec
from tests.sim.scene_helpers import body_speeds

TABLE = 0.75


def test_the_default_scene_settles_on_the_table() -> None:
    scene = build_scene(load_scene_spec(find_scene("tabletop")), seed=1)
    scene.settle(1.0)
    for instance in scene.instances:
        assert body_speeds(scene, instance.bodies).max() < 0.02, instance.id
        z = scene.data.xpos[scene.model.body(instance.id).id][2]
        assert TABLE - 0.002 < z < TABLE + 0.01, instance.id


def test_geoms_map_to_instance_ids() -> None:
    scene = build_scene(load_scene_spec(find_scene("pick_place_toy")))
    table = scene.geom_instances()
    for instance in scene.instances:
        for name in instance.geoms:
            assert table[scene.model.geom(name).id] == instance.index
    assert table[scene.model.geom("table/top").id] == 0
    penguin = scene.instance("penguin")
    assert "penguin/head" in penguin.geoms


def test_the_overview_picture_shows_the_objects() -> None:
    scene = build_scene(load_scene_spec(find_scene("tabletop")))
    image = render_overview(scene, 160, 120)
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.std() > 20


def test_png_encoding_round_trips() -> None:
    rgb = (np.arange(4 * 5 * 3) % 256).astype(np.uint8).reshape(4, 5, 3)
    data = png_bytes(rgb)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    assert (width, height) == (5, 4)
    length = struct.unpack(">I", data[33:37])[0]
    rows = np.frombuffer(zlib.decompress(data[41:41 + length]), np.uint8).reshape(4, 16)
    assert np.array_equal(rows[:, 1:].reshape(4, 5, 3), rgb)


def test_an_object_at_rest_presses_on_the_table_with_its_weight() -> None:
    scene = build_scene(load_scene_spec(find_scene("tabletop")), seed=1)
    scene.settle(1.0)
    robot = MujocoRobot(scene.model, scene.data)
    lego = scene.model.body("red_lego")
    weight = float(scene.model.body_subtreemass[lego.id]) * 9.81
    assert robot.contact_force(("red_lego",), (TABLE_BODY,)) == pytest.approx(weight, rel=0.05)
    assert robot.contact_force(("red_lego",), ("black_cup",)) == 0.0


def test_a_cloth_on_the_table_is_no_geom_of_the_table() -> None:
    # A flex's contacts have no geom (-1): read as an index, that is the last geom, the
    # table's, and a cloth under the fingers would count as the table under them.
    scene = build_scene(load_scene_spec(find_scene("functional_fold")))
    scene.settle(0.5)
    robot = MujocoRobot(scene.model, scene.data)
    flex = scene.data.contact.geom2[:scene.data.ncon] < 0
    assert flex.sum() > 50  # the towel's vertices rest on the table
    assert int(scene.model.geom_bodyid[-1]) == scene.model.body(TABLE_BODY).id
    assert robot.contact_force((TABLE_BODY,), (TABLE_BODY,)) == 0.0
