"""Normals of a point cloud that has none (a camera's), estimated and oriented outward: the
one module that imports open3d.

Each point's normal is the least-variance direction of its neighbours (open3d's PCA over a
hybrid KD-tree search: within `RADIUS_M`, at most `MAX_NN`). Its sign is then chosen:

* toward the camera, when its location is known: a camera sees only the faces turned to
  it, so this is right for every point it saw, thin walls included;
* else by line of sight: the normal points to the side from which the surface can be seen,
  the side with fewer of the cloud's points along a short ray (`REACH_M`). A wall's face
  is outward on the side away from its other face (a bowl's inner face points into the
  bowl, its outer face out of it), where a centroid would point both faces out. Where
  neither ray meets anything (a solid wider than the reach, a flat cloth), away from the
  cloud's centroid; where that is level too (a cloth lying on the table), up, the side a
  table-top object is seen from. A cap's top points up by the first or the second rule.

Measured on the suites' exact clouds (docs/perception.md, "Normals and the contract's
constraint").
"""

import numpy as np
import open3d as o3d  # type: ignore[import-untyped, import-not-found, unused-ignore]
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from maniskill.perception.coloured_cloud import ColouredCloud

Vector = NDArray[np.float64]

#: Neighbours within this radius [m] fit a point's tangent plane: 1.5 times the oracle's
#: 4 mm spacing, so a plane has its 8 grid neighbours; larger, a lego's stud and edges
#: blur into its top (measured: 6 mm gave the lowest median error of 5, 6, 7 and 9 mm).
RADIUS_M = 0.006
#: At most this many of them: a dense camera cloud's plane fit stays local and cheap.
MAX_NN = 30
#: The line-of-sight rays reach this far [m]: past a wall's thickness and a cup's or a
#: bowl's opposite wall, short of a large solid's far side (there the centroid decides).
REACH_M = 0.04
#: Their step [m], and how near [m] a point must lie to a step to block the ray.
RAY_STEP_M = 0.002
RAY_HIT_M = 0.002
#: A normal within this [m] of level with the centroid (its offset along it) tells no side.
LEVEL_M = 0.001


def estimate_normals(points: Vector, viewpoint: Vector | None = None) -> Vector:
    """Unit outward normals (N x 3) of `points` (N x 3) [m], oriented toward `viewpoint`
    [m] (a camera's location, same frame) when given, else outward as the module says.
    A point with fewer than three neighbours within `RADIUS_M` gets open3d's default
    (+z), then oriented.

    Raises:
        ValueError: `points` is not N x 3.
    """
    points = np.array(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points must be N x 3; got shape {points.shape}")
    if len(points) == 0:
        return np.zeros((0, 3))
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=RADIUS_M,
                                                                max_nn=MAX_NN))
    normals = np.asarray(cloud.normals, dtype=np.float64).copy()
    if viewpoint is not None:
        toward = np.asarray(viewpoint, dtype=np.float64).reshape(3) - points
        side = np.einsum("ij,ij->i", normals, toward)
    else:
        side = _line_of_sight(points, normals)
    return normals * np.where(side < 0.0, -1.0, 1.0)[:, None]


def _blocked(tree: cKDTree, points: Vector, directions: Vector) -> NDArray[np.int64]:
    """How many steps of each point's ray along `directions` meet a point of the cloud."""
    hits = np.zeros(len(points), dtype=np.int64)
    for distance in np.arange(RAY_STEP_M, REACH_M + 1e-9, RAY_STEP_M):
        gap, _ = tree.query(points + distance * directions, distance_upper_bound=RAY_HIT_M)
        hits += np.isfinite(gap)
    return hits


def _line_of_sight(points: Vector, normals: Vector) -> Vector:
    """Positive where a normal already points outward: fewer blocked steps ahead than
    behind; on a tie, its offset from the centroid; level with it, its z."""
    tree = cKDTree(points)
    side = (_blocked(tree, points, -normals) - _blocked(tree, points, normals)).astype(float)
    offset = np.einsum("ij,ij->i", normals, points - points.mean(axis=0))
    tie = side == 0.0
    side[tie] = np.where(np.abs(offset[tie]) > LEVEL_M, offset[tie], normals[tie, 2])
    return side


def with_normals(cloud: ColouredCloud, viewpoint: Vector | None = None) -> ColouredCloud:
    """`cloud` itself if it carries normals, else (every normal zero: a camera cloud built
    without them) a copy with estimated ones (`estimate_normals`)."""
    if len(cloud) == 0 or np.any(cloud.normals):
        return cloud
    return ColouredCloud(cloud.name, cloud.points, estimate_normals(cloud.points, viewpoint),
                         cloud.colours)
