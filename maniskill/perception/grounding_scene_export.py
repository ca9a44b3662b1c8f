"""Grounded steps as one GLB scene (binary glTF): the project's only import of trimesh.

The scene graph, under a root node `base_link` that turns base_link's z-up into glTF's
y-up (so viewers show the table level):

- `clouds` / `cloud <id>`: each object's cloud as points in their own RGB;
- `boxes` / `box <id>`: its axis-aligned bounding box as a wireframe (lines in the mean
  colour of its points);
- `step <k> <Skill>` / `<k> <label>`: each step's keypoints as 4 mm spheres coloured per
  label (`keypoint_overlay.label_colours`), and `<k> <label> normal`, the unit normal as a
  30 mm arrow (a shaft and a cone) from the keypoint.

All steps are in one file, one node per step, so a viewer can show or hide each; metres,
as base_link.
"""

from collections.abc import Mapping, Sequence

import numpy as np
import trimesh

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_overlay import NORMAL_LENGTH, RGB

#: The root node's name, and its transform: base_link z-up into glTF's y-up.
ROOT = "base_link"
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0],
                         [0.0, 0.0, 0.0, 1.0]])
#: A keypoint sphere's radius and the normal arrow's shaft radius [m].
SPHERE_RADIUS = 0.004
SHAFT_RADIUS = 0.0008


def _rgba(colour: RGB | np.ndarray) -> np.ndarray:
    return np.append(np.round(np.asarray(colour, dtype=float) * 255.0), 255).astype(np.uint8)


def _group(scene: trimesh.Scene, name: str, parent: str = ROOT) -> str:
    scene.graph.update(frame_from=parent, frame_to=name, matrix=np.eye(4))
    return name


def _box(cloud: ColouredCloud) -> trimesh.path.Path3D:
    """The 12 edges of the cloud's axis-aligned bounding box, in its mean colour."""
    bounds = np.array([cloud.points.min(axis=0), cloud.points.max(axis=0)])
    corners = [(i, j, k) for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    edges = [(a, b) for a in corners for b in corners
             if a < b and sum(x != y for x, y in zip(a, b, strict=True)) == 1]
    axes = [0, 1, 2]
    segments = np.array([[bounds[list(a), axes], bounds[list(b), axes]] for a, b in edges])
    lines: trimesh.path.Path3D = trimesh.load_path(segments)
    lines.colors = np.tile(_rgba(cloud.colours.mean(axis=0)), (len(lines.entities), 1))
    return lines


def _z_onto(direction: np.ndarray) -> np.ndarray:
    """The rotation (3x3) that turns +z onto the unit vector `direction` (Rodrigues)."""
    z = np.array([0.0, 0.0, 1.0])
    axis, cosine = np.cross(z, direction), float(z @ direction)
    if np.linalg.norm(axis) < 1e-9:
        return np.eye(3) if cosine > 0.0 else np.diag([1.0, -1.0, -1.0])
    skew = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]],
                     [-axis[1], axis[0], 0.0]])
    rotation: np.ndarray = np.eye(3) + skew + skew @ skew / (1.0 + cosine)
    return rotation


def _mesh(parts: Sequence[trimesh.Trimesh], colour: RGB) -> trimesh.Trimesh:
    """One mesh of `parts`, every face in `colour`."""
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts[:-1]])
    faces = np.vstack([p.faces + offset for p, offset in zip(parts, offsets, strict=True)])
    return trimesh.Trimesh(np.vstack([p.vertices for p in parts]), faces,
                           face_colors=np.tile(_rgba(colour), (len(faces), 1)), process=False)


def _arrow(start: np.ndarray, normal: np.ndarray, colour: RGB) -> trimesh.Trimesh:
    """A 30 mm arrow from `start` along the unit `normal`: a shaft of 70 %, then a cone."""
    neck = start + 0.7 * NORMAL_LENGTH * normal
    shaft = trimesh.creation.cylinder(radius=SHAFT_RADIUS, segment=np.array([start, neck]))
    # The cone stands on z = 0 pointing +z: turn +z onto the normal, move it to the neck.
    head = trimesh.creation.cone(radius=3.0 * SHAFT_RADIUS, height=0.3 * NORMAL_LENGTH)
    head = trimesh.Trimesh(head.vertices @ _z_onto(normal).T + neck, head.faces,
                           process=False)
    return _mesh([shaft, head], colour)


def _add_keypoint(scene: trimesh.Scene, parent: str, step: int, keypoint: GroundedKeypoint,
                  colour: RGB) -> None:
    name = f"{step} {keypoint.label}"
    sphere = trimesh.creation.icosphere(subdivisions=2, radius=SPHERE_RADIUS)
    sphere = trimesh.Trimesh(sphere.vertices + keypoint.position, sphere.faces, process=False)
    scene.add_geometry(_mesh([sphere], colour), node_name=name, geom_name=name,
                       parent_node_name=parent)
    if keypoint.normal is not None:
        normal = np.asarray(keypoint.normal, dtype=float)
        scene.add_geometry(_arrow(np.asarray(keypoint.position), normal, colour),
                           node_name=f"{name} normal", geom_name=f"{name} normal",
                           parent_node_name=parent)


def grounding_glb(clouds: Sequence[ColouredCloud], steps: Sequence[GroundedStep],
                  colours: Mapping[str, RGB]) -> bytes:
    """The GLB of `clouds` and `steps`' keypoints (see the module docstring); `colours`
    per keypoint label (a label it lacks is drawn grey)."""
    scene = trimesh.Scene()
    scene.graph.update(frame_from=scene.graph.base_frame, frame_to=ROOT, matrix=Z_UP_TO_Y_UP)
    clouds_node, boxes_node = _group(scene, "clouds"), _group(scene, "boxes")
    for cloud in clouds:
        rgba = np.column_stack([np.round(cloud.colours * 255.0),
                                np.full(len(cloud), 255.0)]).astype(np.uint8)
        points = trimesh.PointCloud(np.asarray(cloud.points), colors=rgba)  # type: ignore[no-untyped-call]
        scene.add_geometry(points,
                           node_name=f"cloud {cloud.name}", geom_name=f"cloud {cloud.name}",
                           parent_node_name=clouds_node)
        scene.add_geometry(_box(cloud), node_name=f"box {cloud.name}",
                           geom_name=f"box {cloud.name}", parent_node_name=boxes_node)
    for step in steps:
        parent = _group(scene, f"step {step.index} {step.skill}")
        for keypoint in step.keypoints:
            _add_keypoint(scene, parent, step.index, keypoint,
                          colours.get(keypoint.label, (0.5, 0.5, 0.5)))
    data: bytes = scene.export(file_type="glb")  # type: ignore[no-untyped-call]
    return data
