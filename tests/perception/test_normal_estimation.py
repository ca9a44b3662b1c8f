"""Normals estimated from the cloud alone (open3d), against the exact normals of the suites'
objects (`sim/geom_cloud.sample_cloud`), dropped before estimating: the angle on the outer
surface, the outward orientation (a cap's top points up, a bowl's inner face into the
bowl) and the camera's side when its location is known.

`-s` prints the figures docs/perception.md quotes:
    .venv/bin/pytest tests/perception/test_normal_estimation.py -s -k suites
"""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.perception.normal_estimation import estimate_normals
from maniskill.sim.geom_cloud import part_cloud, sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

Clouds = dict[str, tuple[np.ndarray, np.ndarray]]


@pytest.fixture(scope="module")
def scenes() -> dict[str, BuiltScene]:
    objects = load_object_library()
    names = sorted({task.scene for task in load_suite_tasks()})
    return {n: build_scene(load_scene_spec(find_scene(n), objects), 0, objects) for n in names}


@pytest.fixture(scope="module")
def exact(scenes: dict[str, BuiltScene]) -> Clouds:
    """Every suite object's exact points and normals (each object once)."""
    out: Clouds = {}
    for scene in scenes.values():
        for instance in scene.instances:
            cloud = sample_cloud(scene, instance)
            if instance.id not in out and len(cloud) >= 10:
                out[instance.id] = (np.array(cloud.points), np.array(cloud.normals))
    return out


def _outer(points: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """The points a camera could see: nothing of the cloud along their exact normal within
    15 cm (not a geom's face buried in another, as a cap's underside in the neck)."""
    tree = cKDTree(points)
    clear = np.ones(len(points), dtype=bool)
    for distance in np.arange(0.003, 0.15, 0.003):
        gap, _ = tree.query(points + distance * normals, distance_upper_bound=0.0015)
        clear &= ~np.isfinite(gap)
    return clear


def _angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", a, b), -1.0, 1.0)))


def test_on_the_suites_objects_the_estimate_is_near_the_exact_normal(exact: Clouds) -> None:
    every, flipped = [], {}
    for name, (points, normals) in exact.items():
        outer = _outer(points, normals)
        angle = _angles(estimate_normals(points), normals)[outer]
        every.append(angle)
        flipped[name] = float(np.mean(angle > 90.0))
        print(f"{name:20s} {len(points):6d} points, {outer.mean():4.0%} outer: median "
              f"{np.median(angle):5.1f}°, p90 {np.percentile(angle, 90):5.1f}°, flipped "
              f"{flipped[name]:5.1%}")
    angles = np.concatenate(every)
    print(f"all {len(exact)} objects, {len(angles)} outer points: median "
          f"{np.median(angles):.1f}°, p90 {np.percentile(angles, 90):.1f}°, flipped "
          f"{np.mean(angles > 90.0):.1%}")
    # Measured: median 9.7°, 4.3 % flipped (faceted cups and cones: their exact normals are
    # their segments', the estimate the smooth surface's).
    assert np.median(angles) <= 11.0
    assert np.mean(angles > 90.0) <= 0.06
    assert max(flipped.values()) <= 0.1


@pytest.mark.parametrize("name", ["green_bottle", "blue_water_bottle", "screw_bottle",
                                  "red_screwdriver", "blue_marker"])
def test_on_smooth_primitives_the_median_error_is_under_a_degree(exact: Clouds,
                                                                  name: str) -> None:
    points, normals = exact[name]
    angle = _angles(estimate_normals(points), normals)[_outer(points, normals)]
    assert np.median(angle) <= 1.0


@pytest.mark.parametrize(("scene", "bottle"), [("functional_unscrew", "screw_bottle"),
                                               ("pick_place_bottle_cup", "green_bottle"),
                                               ("pick_place_bottle_cup", "blue_water_bottle")])
def test_a_caps_top_points_up(scenes: dict[str, BuiltScene], scene: str, bottle: str) -> None:
    """The unscrew axis is the cap's top normal: it must point up, +z, not down the bottle."""
    built = scenes[scene]
    cloud = sample_cloud(built, built.instance(bottle))
    cap = part_cloud(built, built.instance(bottle), "cap")
    normals = estimate_normals(cloud.points)
    top = cap.points[:, 2].max()
    # The cap's axis: the middle of its extent in plan. A median follows where the sampling
    # is dense and, 1.6 mm off, let a point 3.5 mm from the rim (inside the estimate's 6 mm
    # neighbourhood of the side) pass for the top's interior.
    axis = (cap.points[:, :2].min(axis=0) + cap.points[:, :2].max(axis=0)) / 2.0
    radius = float(np.linalg.norm(cap.points[:, :2] - axis, axis=1).max())
    on_top = ((np.abs(cloud.points[:, 2] - top) < 1e-6)
              & (np.linalg.norm(cloud.points[:, :2] - axis, axis=1) < radius - 0.006))
    assert on_top.sum() >= 5
    up = _angles(normals[on_top], np.tile([0.0, 0.0, 1.0], (int(on_top.sum()), 1)))
    assert up.max() <= 3.0, up


def test_a_bowls_inner_face_points_into_it_and_its_outer_face_out(exact: Clouds) -> None:
    """A thin wall: both faces share their neighbours; the line of sight tells them apart,
    where a centroid would point both out."""
    points, normals = exact["white_bowl"]
    outer = _outer(points, normals)
    agree = np.einsum("ij,ij->i", estimate_normals(points), normals)[outer] > 0.0
    assert agree.mean() >= 0.93  # measured 0.948


def test_toward_a_camera_every_normal_faces_it(exact: Clouds) -> None:
    points, _ = exact["red_bowl"]
    camera = points.mean(axis=0) + np.array([-0.3, 0.0, 0.5])
    normals = estimate_normals(points, viewpoint=camera)
    assert (np.einsum("ij,ij->i", normals, camera - points) >= 0.0).all()
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)


def test_a_flat_cloth_faces_up_and_bad_input_is_refused() -> None:
    u, v = np.meshgrid(np.linspace(0.0, 0.1, 11), np.linspace(0.0, 0.1, 11))
    cloth = np.column_stack([u.ravel(), v.ravel(), np.full(u.size, 0.75)])
    assert np.allclose(estimate_normals(cloth), [0.0, 0.0, 1.0])
    assert estimate_normals(np.zeros((0, 3))).shape == (0, 3)
    with pytest.raises(ValueError, match=r"points must be N x 3; got shape \(4, 2\)"):
        estimate_normals(np.zeros((4, 2)))
