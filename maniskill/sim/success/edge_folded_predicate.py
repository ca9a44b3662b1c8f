"""Folding success: a towel's edge folded onto its centre line, within 3 cm."""

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import flex_vertices, instance

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene

#: The folded edge's mean distance [m] to the centre line must be at most this (issue 3).
FOLD_DISTANCE = 0.03
#: The towel's edges in its own frame (yaw 0: as the robot sees it): near -x, far +x,
#: right -y, left +y; `any` takes the edge nearest its centre line.
EDGES = ("near", "far", "left", "right", "any")


def _grid_lines(vertices: np.ndarray, edge: str) -> tuple[np.ndarray, np.ndarray]:
    """(edge vertices (n x 3), centre line (n x 3)) of an n x n flex grid, whose vertex
    k = i·n + j sits at grid row i (along the towel's x) and column j (along its y)."""
    n = math.isqrt(len(vertices))
    grid = vertices.reshape(n, n, 3)
    low, high = (n - 1) // 2, n // 2
    if edge in ("near", "far"):
        line = 0.5 * (grid[low] + grid[high])
        return (grid[0] if edge == "near" else grid[n - 1]), line
    line = 0.5 * (grid[:, low] + grid[:, high])
    return (grid[:, 0] if edge == "right" else grid[:, n - 1]), line


def _distances(points: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Each point's distance [m] to the polyline `line` (its segments)."""
    a, b = line[:-1], line[1:]
    ab = b - a
    t = np.einsum("psk,sk->ps", points[:, None, :] - a[None], ab) / np.einsum("sk,sk->s",
                                                                                ab, ab)
    nearest = a[None] + np.clip(t, 0.0, 1.0)[..., None] * ab[None]
    distances: np.ndarray = np.linalg.norm(points[:, None, :] - nearest, axis=2).min(axis=1)
    return distances


@dataclass(frozen=True)
class EdgeFolded:
    """`edge` of cloth `object` is folded onto the towel's centre line (the line midway
    between that edge and the opposite one, through the cloth's current vertices).

    Measures the mean distance [m] of the edge's vertices to the centre line (3-D, so an
    edge lying on the cloth over its centre line is ~1 cloth thickness away); passes at
    ≤ 0.03 m. `edge` is one of `EDGES`; `any` reports the best edge.
    """

    object: str
    edge: str = "any"

    @property
    def name(self) -> str:
        """Its registry name."""
        return "edge_folded"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: no such object, or it is not a cloth."""
        instance(world, self.name, self.object)
        vertices = flex_vertices(world, self.name, self.object)
        edges = EDGES[:4] if self.edge == "any" else (self.edge,)
        measured = {}
        for edge in edges:
            points, line = _grid_lines(vertices, edge)
            measured[edge] = float(_distances(points, line).mean())
        best = min(measured, key=lambda e: measured[e])
        distance = measured[best]
        return SuccessResult(self.name, compare(distance, "<=", FOLD_DISTANCE), distance,
                             FOLD_DISTANCE, "m", "<=",
                             f"mean distance of the {best} edge of '{self.object}' to its "
                             f"centre line")
