"""The points of an object's cloud still in play while a keypoint query narrows them (and
which step left how many), the part chain's order (regions, then surfaces within them),
and the slab of points nearest an extreme that a relation such as "nearest the robot" keeps.
"""

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.perception.coloured_cloud import ColouredCloud

Vector = NDArray[np.float64]

#: Parts that are regions of the object (applied first), then surfaces within them.
REGIONS = ("head", "handle", "cap", "neck", "body")
#: Points within this distance [m] of a relation's extreme form its slab.
SLAB_M = 0.005


@dataclass
class NarrowedPoints:
    """The indices still in play and how they got there."""

    cloud: ColouredCloud
    index: NDArray[np.int64]
    steps: list[tuple[str, int]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def keep(self, why: str, mask: NDArray[np.bool_], optional: bool = False) -> None:
        kept = self.index[mask]
        if len(kept) == 0:
            if optional:
                self.warnings.append(f"{why}: no point of it; dropped")
                return
            raise ValueError(why)
        self.index = kept
        self.steps.append((why, len(kept)))

    @property
    def points(self) -> Vector:
        return np.asarray(self.cloud.points[self.index])

    @property
    def normals(self) -> Vector:
        return np.asarray(self.cloud.normals[self.index])

    def sub(self) -> ColouredCloud:
        return ColouredCloud(self.cloud.name, self.points, self.normals,
                             self.cloud.colours[self.index])


def slab(score: Vector, lowest: bool) -> NDArray[np.bool_]:
    extreme = score.min() if lowest else score.max()
    return np.asarray(np.abs(score - extreme) <= SLAB_M)
