"""The GLB of grounded steps loads back with trimesh: one coloured point cloud and one box
per object, a sphere per keypoint where it was grounded and its normal as an arrow, under
a root that turns base_link's z-up into glTF's y-up."""

import io

import numpy as np
import pytest
import trimesh

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.grounding_scene_export import ROOT, SPHERE_RADIUS, grounding_glb
from maniskill.perception.keypoint_overlay import NORMAL_LENGTH

LEGO = ColouredCloud(
    "red_lego",
    np.random.default_rng(0).uniform([0.36, -0.01, 0.75], [0.40, 0.03, 0.78], (60, 3)),
    np.tile([0.0, 0.0, 1.0], (60, 1)), np.tile([1.0, 0.0, 0.0], (60, 1)))
CUP = ColouredCloud("black_cup", np.random.default_rng(1).uniform(
    [0.44, 0.18, 0.75], [0.48, 0.22, 0.84], (40, 3)), np.tile([0.0, 0.0, 1.0], (40, 1)),
    np.tile([0.1, 0.1, 0.1], (40, 1)))
GRASP = GroundedStep(0, "Grasp", None, {}, "hash", (
    GroundedKeypoint("grasp_left", np.array([0.38, 0.03, 0.765]), np.array([0.0, 1.0, 0.0])),
    GroundedKeypoint("grasp_right", np.array([0.38, -0.01, 0.765]),
                     np.array([0.0, -1.0, 0.0]))), None, None)
ABOVE = GroundedStep(2, "MoveTo", "above", {}, "hash", (
    GroundedKeypoint("target_point", np.array([0.46, 0.2, 0.84])),), None, None)
COLOURS = {"grasp_left": (0.0, 0.0, 1.0), "grasp_right": (1.0, 0.5, 0.0)}


@pytest.fixture(scope="module")
def scene() -> trimesh.Scene:
    data = grounding_glb([LEGO, CUP], [GRASP, ABOVE], COLOURS)
    loaded = trimesh.load(io.BytesIO(data), file_type="glb")
    assert isinstance(loaded, trimesh.Scene)
    return loaded


def _in_base_link(scene: trimesh.Scene, node: str) -> tuple[np.ndarray, object]:
    """A node's vertices in base_link (the root's y-up turn undone) and its geometry."""
    transform, name = scene.graph[node]
    geometry = scene.geometry[name]
    to_base = np.linalg.inv(scene.graph[ROOT][0]) @ transform
    return trimesh.transform_points(np.asarray(geometry.vertices), to_base), geometry


def test_the_nodes_are_grouped_by_object_and_by_step(scene: trimesh.Scene) -> None:
    parents = scene.graph.transforms.parents
    assert parents["clouds"] == parents["boxes"] == ROOT
    assert parents["step 0 Grasp"] == parents["step 2 MoveTo"] == ROOT
    assert sorted(scene.graph.nodes_geometry) == sorted([
        "cloud red_lego", "cloud black_cup", "box red_lego", "box black_cup",
        "0 grasp_left", "0 grasp_left normal", "0 grasp_right", "0 grasp_right normal",
        "2 target_point"])
    assert parents["0 grasp_left normal"] == "step 0 Grasp"
    assert parents["2 target_point"] == "step 2 MoveTo"


def test_the_root_turns_z_up_into_y_up(scene: trimesh.Scene) -> None:
    root = scene.graph[ROOT][0]
    assert root[:3, :3] @ np.array([0.0, 0.0, 1.0]) == pytest.approx([0.0, 1.0, 0.0])


def test_each_cloud_keeps_its_points_and_colours(scene: trimesh.Scene) -> None:
    points, cloud = _in_base_link(scene, "cloud red_lego")
    assert isinstance(cloud, trimesh.PointCloud)
    assert points == pytest.approx(LEGO.points)
    assert (np.asarray(cloud.colors)[:, :3] == [255, 0, 0]).all()
    assert len(scene.geometry["cloud black_cup"].vertices) == 40


def test_a_box_spans_its_clouds_bounds(scene: trimesh.Scene) -> None:
    corners, box = _in_base_link(scene, "box black_cup")
    assert isinstance(box, trimesh.path.Path3D)
    assert len(box.vertices) == 24  # 12 edges, as glTF lines
    assert corners.min(axis=0) == pytest.approx(CUP.points.min(axis=0))
    assert corners.max(axis=0) == pytest.approx(CUP.points.max(axis=0))


def test_a_keypoint_is_a_sphere_at_its_position_and_its_normal_an_arrow(
        scene: trimesh.Scene) -> None:
    sphere, mesh = _in_base_link(scene, "0 grasp_left")
    assert sphere.mean(axis=0) == pytest.approx([0.38, 0.03, 0.765], abs=1e-6)
    assert np.linalg.norm(sphere - [0.38, 0.03, 0.765], axis=1) == pytest.approx(
        SPHERE_RADIUS, rel=1e-3)
    assert isinstance(mesh, trimesh.Trimesh)
    assert (mesh.visual.face_colors[:, :3] == [0, 0, 255]).all()
    arrow, _ = _in_base_link(scene, "0 grasp_right normal")
    along = (arrow - [0.38, -0.01, 0.765]) @ np.array([0.0, -1.0, 0.0])
    assert along.min() == pytest.approx(0.0, abs=1e-6)
    assert along.max() == pytest.approx(NORMAL_LENGTH)
    tip = arrow[np.argmax(along)]
    assert tip == pytest.approx([0.38, -0.01 - NORMAL_LENGTH, 0.765], abs=1e-6)


def test_a_label_without_a_colour_is_grey(scene: trimesh.Scene) -> None:
    colours = scene.geometry["2 target_point"].visual.face_colors
    assert (colours[:, :3] == [128, 128, 128]).all()
