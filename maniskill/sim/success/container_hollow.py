"""The hollow of a container (cup, bowl, box): the region an object counts as "in".

The hollow is a vertical cylinder (round containers, whose bottom is a disc) or a box
(boxes), in the container's own frame, from its floor plane (z = 0) to its rim (its top);
its horizontal size runs to the middle of its wall (the wall pieces' centres). Read from the
library's primitives, so every concave library object has one.
"""

from dataclasses import dataclass

import numpy as np

from maniskill.sim.objects.object_spec import ObjectSpec


@dataclass(frozen=True)
class ContainerHollow:
    """`round`: radius `half[0]` [m]; else half-sizes `half` (x, y) [m]; `height` [m]."""

    round: bool
    half: tuple[float, float]
    height: float

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """For points (N x 3) [m] in the container's frame: their distance [m] to the hollow,
        negative inside (how deep inside its nearest boundary)."""
        points = np.atleast_2d(points)
        if self.round:
            horizontal = np.hypot(points[:, 0], points[:, 1]) - self.half[0]
        else:
            q = np.abs(points[:, :2]) - np.array(self.half)
            horizontal = (np.linalg.norm(np.maximum(q, 0.0), axis=1)
                          + np.minimum(q.max(axis=1), 0.0))
        vertical = np.abs(points[:, 2] - self.height / 2) - self.height / 2
        both = np.column_stack([horizontal, vertical])
        distance: np.ndarray = (np.linalg.norm(np.maximum(both, 0.0), axis=1)
                                + np.minimum(both.max(axis=1), 0.0))
        return distance


def hollow_of(spec: ObjectSpec) -> ContainerHollow | None:
    """The hollow of library object `spec`, or None when it is not a container (it needs a
    `bottom` and a `wall` part)."""
    walls = [p for p in spec.primitives if p.part == "wall"]
    bottoms = [p for p in spec.primitives if p.part == "bottom"]
    if not walls or not bottoms:
        return None
    _, high = spec.bounds()
    height = float(high[2])
    if bottoms[0].type == "cylinder":
        radius = max(float(np.hypot(p.pos[0], p.pos[1])) for p in walls)
        return ContainerHollow(True, (radius, radius), height)
    half_x = max(abs(p.pos[0]) for p in walls)
    half_y = max(abs(p.pos[1]) for p in walls)
    return ContainerHollow(False, (half_x, half_y), height)
