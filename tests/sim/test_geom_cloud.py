"""The oracle's exact clouds: on the surfaces of an object's geoms, with outward normals."""

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np

from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec


def test_the_lego_cloud_lies_on_its_box_and_faces_out() -> None:
    scene = build_scene(load_scene_spec(find_scene("tabletop")), 0)
    cloud = sample_cloud(scene, scene.instance("red_lego"))
    assert len(cloud) > 500
    z = cloud.points[:, 2]
    top, bottom = cloud.normals[z > z.max() - 1e-6], cloud.normals[z < z.min() + 1e-6]
    # The studs' tops face up (their side walls' top rows face sideways), the underside down.
    assert np.all((top[:, 2] > 0.99) | (np.abs(top[:, 2]) < 1e-6))
    assert np.any(top[:, 2] > 0.99)
    assert np.all((bottom[:, 2] < -0.99) | (np.abs(bottom[:, 2]) < 1e-6))
    assert np.allclose(np.linalg.norm(cloud.normals, axis=1), 1.0)
    assert np.allclose(cloud.colours[0], scene.model.geom_rgba[
        scene.model.geom(scene.instance("red_lego").geoms[0]).id][:3])
    assert cloud.points[:, 2].min() > 0.74  # on the table, not under it


def test_no_point_of_a_cloud_lies_inside_another_of_its_geoms() -> None:
    # The rope's capsules overlap at every joint; their buried ends are no surface.
    scene = build_scene(load_scene_spec(find_scene("pick_place_cable_towel")), 0)
    rope = scene.instance("red_rope")
    cloud = sample_cloud(scene, rope)
    model, data = scene.model, scene.data
    bodies = {model.body(name).id for name in rope.bodies}
    capsules = [g for g in range(model.ngeom) if int(model.geom_bodyid[g]) in bodies
                and int(model.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_CAPSULE)]
    assert len(capsules) >= 12 and len(cloud) > 500
    for g in capsules:
        radius, half = model.geom_size[g][:2]
        local = (cloud.points - data.geom_xpos[g]) @ data.geom_xmat[g].reshape(3, 3)
        axis = np.column_stack([np.zeros((len(local), 2)), np.clip(local[:, 2], -half, half)])
        depth = radius - np.linalg.norm(local - axis, axis=1)
        assert float(depth.max()) <= 0.0005 + 1e-9


def test_a_cloth_cloud_is_its_two_faces_a_sheet_thickness_apart() -> None:
    scene = build_scene(load_scene_spec(find_scene("pick_place_cable_towel")), 0)
    cloud = sample_cloud(scene, scene.instance("blue_towel"))
    model = scene.model
    flex = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, "blue_towel")
    radius, count = float(model.flex_radius[flex]), int(model.flex_vertnum[flex])
    top, bottom = cloud.points[:count], cloud.points[count:]
    assert len(cloud) == 2 * count == 98  # the 7 x 7 grid, twice
    assert np.allclose(top - bottom, [0.0, 0.0, 2 * radius])
    assert np.allclose(cloud.normals[:count], [0.0, 0.0, 1.0])
    assert np.allclose(cloud.normals[count:], [0.0, 0.0, -1.0])
    # Laid out flat over the table, not into it (it settles the last 2 mm when run).
    assert np.ptp(bottom[:, 2]) < 1e-6 and 0.75 <= float(bottom[0, 2]) <= 0.7525
