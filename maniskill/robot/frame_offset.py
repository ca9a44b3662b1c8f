"""A named frame fixed to a parent link by an offset (xyz [m], URDF rpy [rad])."""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.robot.rotations import rpy_to_matrix


@dataclass(frozen=True)
class FrameOffset:
    """The frame `name`, fixed at `xyz` [m], `rpy` [rad] in its `parent` link."""

    name: str
    parent: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]

    @property
    def rotation(self) -> NDArray[np.float64]:
        """The frame's axes in the parent frame (3x3)."""
        return rpy_to_matrix(self.rpy)
