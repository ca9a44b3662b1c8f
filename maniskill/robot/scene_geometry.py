"""The scene as the robot model checks it: obstacle boxes, boxes carried by a robot frame,
and contacts (the robot side of `compile/scene_collision.py`).

Obstacles are boxes in base_link standing upright (an object's points, inflated a little,
turned about z to the minimum-area rectangle of its footprint, or a disc's upright cylinder;
or the table below its top): a box standing at 45° is checked as itself, not as the larger
square around it. A carried
box (a held object) is fixed in a robot frame, such as a tool-centre point, and moves with
it. `RobotModel.scene_geometry` turns them, with the robot links to check, into a
`SceneGeometry` (coal shapes and collision pairs, built once);
`RobotModel.scene_contacts(q, scene, margin)` then lists every link (or carried box) closer
than the margin to an obstacle at `q`, with the distance.
"""

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from maniskill.geometry.footprint_rectangle import footprint
from maniskill.read_only_array import read_only_array
from maniskill.robot.errors import ConfigurationError
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ObstacleBox:
    """A box in base_link: `centre` [m], `half_extents` [m] (all > 0) along the axes of
    `rotation` (the columns; identity: axis-aligned); with a `radius` [m], the upright
    cylinder of that radius inside it (a disc's footprint: the box's corners stand 41 % of
    the radius beyond it).

    Raises:
        ConfigurationError: a value that is not finite or a half extent that is not positive.
    """

    name: str
    centre: Vector
    half_extents: Vector
    rotation: Vector = field(default_factory=lambda: np.eye(3))
    radius: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre", read_only_array(self.centre, (3,)))
        object.__setattr__(self, "half_extents", read_only_array(self.half_extents, (3,)))
        object.__setattr__(self, "rotation", read_only_array(self.rotation, (3, 3)))
        if not (np.all(np.isfinite(self.centre)) and np.all(np.isfinite(self.half_extents))
                and np.all(self.half_extents > 0.0)):
            raise ConfigurationError(
                f"obstacle {self.name!r}: centre {self.centre.tolist()} and half extents "
                f"{self.half_extents.tolist()} must be finite and the extents positive", ())

    @property
    def top(self) -> float:
        """The box's top [m] (z in base_link)."""
        return float(self.centre[2] + self.half_extents[2])

    @classmethod
    def around(cls, name: str, points: Vector, inflation: float = 0.005) -> "ObstacleBox":
        """The box of `points` (N x 3) [m], grown by `inflation` [m] on every side.

        Raises:
            ConfigurationError: no points, or points that are not finite.
        """
        array = np.asarray(points, dtype=float).reshape(-1, 3)
        if len(array) == 0 or not np.all(np.isfinite(array)):
            raise ConfigurationError(f"obstacle {name!r}: no finite points", ())
        low, high = array.min(axis=0) - inflation, array.max(axis=0) + inflation
        return cls(name, (low + high) / 2.0, np.maximum((high - low) / 2.0, 1e-4))

    @classmethod
    def upright_around(cls, name: str, points: Vector, inflation: float = 0.005
                       ) -> "ObstacleBox":
        """The upright box of `points` (N x 3) [m]: its footprint's minimum-area rectangle
        over their height, grown by `inflation` [m] on every side; for a disc's footprint
        the upright cylinder around them, so grown (its rectangle may turn any way).

        Raises:
            ConfigurationError: no points, or points that are not finite.
        """
        array = np.asarray(points, dtype=float).reshape(-1, 3)
        if len(array) == 0 or not np.all(np.isfinite(array)):
            raise ConfigurationError(f"obstacle {name!r}: no finite points", ())
        rectangle = footprint(array)
        low, high = float(array[:, 2].min()), float(array[:, 2].max())
        if rectangle.disc:  # an upright cylinder: a disc's rectangle may turn any way
            centre = np.array([*rectangle.centre, (low + high) / 2.0])
            radius = float(np.linalg.norm(array[:, :2] - centre[:2], axis=1).max()) + inflation
            half = np.array([radius, radius, (high - low) / 2.0 + inflation])
            return cls(name, centre, np.maximum(half, 1e-4), np.eye(3), max(radius, 1e-4))
        along, across = np.array(rectangle.long_axis), np.array(rectangle.short_axis)
        rotation = np.array([[along[0], across[0], 0.0], [along[1], across[1], 0.0],
                             [0.0, 0.0, 1.0]])
        if np.linalg.det(rotation) < 0.0:  # a right-handed frame: flip the short axis
            rotation[:, 1] *= -1.0
        centre = np.array([*rectangle.centre, (low + high) / 2.0])
        half = np.array([rectangle.length, rectangle.width, high - low]) / 2.0 + inflation
        return cls(name, centre, np.maximum(half, 1e-4), rotation)


@dataclass(frozen=True, eq=False)
class CarriedBox:
    """A box fixed in robot frame `frame` (e.g. `left_tcp`): its centre [m] and rotation in
    that frame, and its half extents [m]; with a `radius` [m], the cylinder of that radius
    about the box's z inside it (a cup carried tilted: the box's corners reach 19 mm below
    its wall where the cup is 9 cm across)."""

    name: str
    frame: str
    centre: Vector
    half_extents: Vector
    rotation: Vector = field(default_factory=lambda: np.eye(3))
    radius: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre", read_only_array(self.centre, (3,)))
        object.__setattr__(self, "half_extents", read_only_array(self.half_extents, (3,)))
        object.__setattr__(self, "rotation", read_only_array(self.rotation, (3, 3)))

    @classmethod
    def around(cls, name: str, frame: str, points_in_frame: Vector,
               inflation: float = 0.005) -> "CarriedBox":
        """The box (axes of `frame`) of `points_in_frame` (N x 3) [m], grown by `inflation`.

        Raises:
            ConfigurationError: no points, or points that are not finite.
        """
        box = ObstacleBox.around(name, points_in_frame, inflation)
        return cls(name, frame, box.centre, box.half_extents)

    @classmethod
    def upright_in(cls, name: str, frame: str, frame_pose: Pose, points: Vector,
                   inflation: float = 0.005) -> "CarriedBox":
        """The upright box of `points` (N x 3, base_link) as they rest
        (`ObstacleBox.upright_around`), fixed in `frame`, which is at `frame_pose` now: the
        box turns with the object, whatever way the frame holds it (a cup pinched by a
        tilted hand keeps its own box, not the larger one along the hand's axes).

        Raises:
            ConfigurationError: no points, or points that are not finite.
        """
        box = ObstacleBox.upright_around(name, points, inflation)
        into = frame_pose.inverse()
        return cls(name, frame, into.apply(box.centre), box.half_extents,
                   into.rotation @ box.rotation, box.radius)


@dataclass(frozen=True, eq=False)
class SceneContact:
    """A robot link (or carried box) within the margin of an obstacle: the signed distance
    [m] between them (negative: they overlap)."""

    link: str
    obstacle: str
    distance: float


@dataclass(frozen=True, eq=False)
class SceneGeometry:
    """The coal shapes of the checked links, carried boxes and obstacles, with one collision
    pair per (shape, obstacle) and the (link or carried box, obstacle) names of each pair.
    Built by `RobotModel.scene_geometry`; used by `RobotModel.scene_contacts`."""

    links: tuple[str, ...]
    obstacles: tuple[ObstacleBox, ...]
    carried: tuple[CarriedBox, ...]
    pair_names: tuple[tuple[str, str], ...]
    _geometry: Any = field(repr=False)
    _data: Any = field(repr=False)
    _margin: list[float] = field(default_factory=lambda: [-1.0], repr=False)


def nearest_per_pair(contacts: Iterable[SceneContact]) -> tuple[SceneContact, ...]:
    """The closest contact of each (link, obstacle), sorted by distance then names."""
    best: dict[tuple[str, str], SceneContact] = {}
    for contact in contacts:
        key = (contact.link, contact.obstacle)
        if key not in best or contact.distance < best[key].distance:
            best[key] = contact
    return tuple(sorted(best.values(), key=lambda c: (c.distance, c.link, c.obstacle)))
