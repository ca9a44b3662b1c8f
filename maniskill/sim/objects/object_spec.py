"""The records of the object library: an instance, its paper category kappa(x), its parts.

An object's frame has its origin on the table under the object's middle, z up; its
geometry is a tuple of convex `Primitive`s, each belonging to one named semantic part.
A scene names each geom `<instance>/<part>` (or `<instance>/<part>/<k>` when the part has
several), so perception and success predicates can find a part and segment an instance.
"""

import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from maniskill.sim.objects.fixture_spec import FixtureSpec

#: The paper's 8 pick-and-place groups (section V), in its table's order.
GROUPS = ("bottle_cup", "pen", "cable_towel", "bowl", "toy", "tool", "cone", "lego")
#: Groups of the library that are targets only (not in the paper's 30 instances).
TARGET_GROUPS = ("container",)
#: Groups of the functional tasks' fixtures (screw cap, push button, beads, folding towel).
FIXTURE_GROUPS = ("fixture",)
RIGIDITIES = ("rigid", "deformable")
SIZES = ("small", "medium", "large")
SHAPES = ("cylindrical", "elongated", "concave", "box", "conical", "irregular", "linear",
          "flat")
#: How an instance is simulated: one free rigid body, a chain of capsules, a flex cloth, or a
#: body mounted on the table (no free joint) whose fixture part moves on its own joint.
BODY_KINDS = ("rigid", "cable", "cloth", "mounted")
PRIMITIVE_TYPES = ("box", "sphere", "cylinder", "capsule", "ellipsoid")


@dataclass(frozen=True)
class Kappa:
    """The paper's object category kappa(x): rigidity, size and shape words."""

    rigidity: str
    size: str
    shape: str

    def as_dict(self) -> dict[str, str]:
        """{"rigidity", "size", "shape"}."""
        return {"rigidity": self.rigidity, "size": self.size, "shape": self.shape}


@dataclass(frozen=True)
class Primitive:
    """One convex geom in the object's frame.

    `size` follows MuJoCo: box half-sizes (3) [m]; sphere radius (1); cylinder and
    capsule radius and half-length along the local z (2); ellipsoid semi-axes (3).
    `quat` is (w, x, y, z); `rgba` in 0..1.
    """

    part: str
    type: str
    size: tuple[float, ...]
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    rgba: tuple[float, float, float, float]

    def half_extents(self) -> np.ndarray:
        """The half-sizes [m] of its axis-aligned bounding box in the object frame."""
        if self.type == "box" or self.type == "ellipsoid":
            local = np.array(self.size)
        elif self.type == "sphere":
            local = np.full(3, self.size[0])
        elif self.type == "cylinder":
            local = np.array([self.size[0], self.size[0], self.size[1]])
        else:
            local = np.array([self.size[0], self.size[0], self.size[1] + self.size[0]])
        w, x, y, z = self.quat
        rotation = Rotation.from_quat([x, y, z, w]).as_matrix()
        extents: np.ndarray = np.abs(rotation) @ local
        return extents


@dataclass(frozen=True)
class CableSpec:
    """A cable as a chain of `segments` capsules [m] joined by ball joints with bending
    `stiffness` [N m/rad] and `damping` [N m s/rad]."""

    length: float
    radius: float
    segments: int
    stiffness: float
    damping: float


@dataclass(frozen=True)
class ClothSpec:
    """A cloth as a MuJoCo flexcomp grid of `count` x `count` vertices, `spacing` [m]
    apart, with collision `radius` [m]."""

    count: int
    spacing: float
    radius: float


@dataclass(frozen=True)
class ObjectSpec:
    """One instance of the library (the paper's "object instance")."""

    name: str
    group: str
    kappa: Kappa
    colour: str
    description: str
    mass: float
    friction: float
    body: str
    primitives: tuple[Primitive, ...]
    cable: CableSpec | None = None
    cloth: ClothSpec | None = None
    fixture: FixtureSpec | None = None

    @property
    def parts(self) -> tuple[str, ...]:
        """Its semantic part names, in the order they first appear (a bead cup's beads last,
        as part `bead`)."""
        names = tuple(dict.fromkeys(p.part for p in self.primitives))
        return names + (("bead",) if self.fixture is not None and self.fixture.kind == "beads"
                        else ())

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lowest, highest) corner [m] of its bounding box in the object frame."""
        low, high = self._bounds
        return low.copy(), high.copy()

    @functools.cached_property
    def _bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lows = [np.array(p.pos) - p.half_extents() for p in self.primitives]
        highs = [np.array(p.pos) + p.half_extents() for p in self.primitives]
        return np.min(lows, axis=0), np.max(highs, axis=0)

    @functools.cached_property
    def footprint(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) [m] of its shadow on the table, object frame."""
        low, high = self.bounds()
        return float(low[0]), float(high[0]), float(low[1]), float(high[1])

    @property
    def height(self) -> float:
        """Its height above the table [m] at rest in the object frame."""
        low, high = self.bounds()
        return float(high[2] - low[2])
