"""One object's coloured point cloud in base_link: what a grounder hands the keypoint
resolver, whether it sampled the true geometry (oracle) or fused camera views."""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.read_only_array import read_only_array

Vector = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ColouredCloud:
    """`points` (N x 3) [m] in base_link, their unit outward `normals` (N x 3) and RGB
    `colours` (N x 3, 0..1) of the object `name`. Arrays are copied and read-only.

    Raises:
        ValueError: the three arrays do not have one row per point.
    """

    name: str
    points: Vector
    normals: Vector
    colours: Vector

    def __post_init__(self) -> None:
        for field in ("points", "normals", "colours"):
            object.__setattr__(self, field, read_only_array(getattr(self, field), (-1, 3)))
        rows = {len(self.points), len(self.normals), len(self.colours)}
        if len(rows) != 1:
            raise ValueError(f"cloud of '{self.name}': points, normals and colours have "
                             f"{len(self.points)}, {len(self.normals)} and "
                             f"{len(self.colours)} rows")

    def __len__(self) -> int:
        return len(self.points)
