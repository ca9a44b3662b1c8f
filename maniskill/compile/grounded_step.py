"""What the compiler needs of one grounded atomic step (the paper's theta_i).

Everything is in `base_link` (metres). Perception builds these from images;
tests build them from the world's object geometry. Nothing here reads the
simulator.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from maniskill.read_only_array import read_only_array
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class GroundedKeypoint:
    """A contract keypoint found in the scene: its position [m] and the unit surface
    normal there (None where the contract asks for no normal)."""

    label: str
    position: Vector
    normal: Vector | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", read_only_array(self.position, (3,)))
        if self.normal is not None:
            object.__setattr__(self, "normal", read_only_array(self.normal, (3,)))


@dataclass(frozen=True, eq=False)
class ObjectGeometry:
    """An object as perception sees it: its points [m] (N x 3) and its dimensions [m]
    (`height`, `length`, `width`, `depth`, `diameter`; see docs/dsl.md)."""

    name: str
    points: Vector
    dimensions: Mapping[str, float]

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", read_only_array(self.points, (-1, 3)))
        object.__setattr__(self, "dimensions", dict(self.dimensions))

    @property
    def top(self) -> float:
        """The highest point's z [m]."""
        return float(self.points[:, 2].max())

    @property
    def centroid(self) -> Vector:
        """The mean of the points [m]."""
        return read_only_array(self.points.mean(axis=0))


@dataclass(frozen=True, eq=False)
class HeldObject:
    """An object in a gripper: which arm, and the object's frame in the tool frame
    (so that its points move with the tool)."""

    arm: str
    object: str
    pose_in_tool: Pose


@dataclass(frozen=True, eq=False)
class GroundedStep:
    """One atomic step, grounded: its FilledSkill, its keypoints and the geometry it acts on.

    `index` is the step's place in the atomic program; `artifact` the FilledSkill
    document and `artifact_hash` its content hash; `held` / `target` the geometry
    of the objects in the step's roles; `obstacles` every other object; `holding`
    what each arm holds when the step starts.
    """

    index: int
    skill: str
    mode: str | None
    artifact: Mapping[str, Any]
    artifact_hash: str
    keypoints: tuple[GroundedKeypoint, ...]
    held: ObjectGeometry | None
    target: ObjectGeometry | None
    obstacles: tuple[ObjectGeometry, ...] = ()
    table_height: float = 0.75
    holding: tuple[HeldObject, ...] = field(default=())

    def keypoint(self, label: str) -> GroundedKeypoint | None:
        """The grounded keypoint `label`, or None."""
        return next((k for k in self.keypoints if k.label == label), None)
