"""A filled contract's normal constraint as the keypoint resolver checks it: which vector is
measured against what, per keypoint label.

Surface keypoints (`press_point`, `pivot`, `target_point`, any label but a grasp contact):
the point's outward normal is the constraint's direction itself. Press pushes along its
reverse (`compile/template_instantiation.py`: the anchor's inward normal), a turning Rotate
turns about it (`surface_normal(pivot)`), so

* `upright`: the angle between the normal and +z is at most the tolerance (a face that
  looks up; a face looking down is 180° off);
* `horizontal`: the normal's angle to the xy plane is at most the tolerance (a side face);
* a range `a .. b deg from world_z`: the angle to +z lies in a - tol .. b + tol; from
  `world_xy`: the (signed, up positive) angle above the xy plane does.

Grasp (`grasp_left`, `grasp_right`): the class names the approach (`compile/grasp_pose.py`):
`upright` from above, `horizontal` level, a range tilted by its middle from vertical (from
world_xy: 90° less it). The jaws close perpendicular to their approach, so the closing line,
from `grasp_left` to a candidate for `grasp_right` (the vector checked for that label), must
be perpendicular to some approach of that tilt θ: that holds exactly when its angle to the
xy plane is at most θ. The check is that angle against θ + tolerance: `upright` asks for a
level closing line, `horizontal` for nothing (any line has a level approach
perpendicular to it), and `grasp_left` is not checked. The contacts' normals are not the
class: a cloth pinched from above faces up, a bowl's rim is tilted 33°, a cap's top edge
faces up, all grasped top-down (read as "contact normals level", 18 shipped steps that
ground and compile were refused).

`none`, and every keypoint of a skill whose contract says none, is not checked.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]

#: The classes a filled contract's `normal.constraint` may take.
CONSTRAINTS = ("upright", "horizontal", "range", "none")
#: What a range may be measured from.
REFERENCES = ("world_z", "world_xy")
#: The labels that are a parallel-jaw grasp's contacts (checked against the approach).
GRASP_CONTACTS = ("grasp_left", "grasp_right")
#: The label whose closing line (from the first contact) is checked.
CLOSING = "grasp_right"


@dataclass(frozen=True)
class NormalCheck:
    """One vector measured (a normal; `grasp_right`'s closing line): `angle_deg` (to +z,
    or to the xy plane, as the module says for the label; NaN for no vector) and whether
    it `passes`."""

    angle_deg: float
    passes: bool


@dataclass(frozen=True)
class NormalConstraint:
    """`constraint` (one of `CONSTRAINTS`), its `tolerance_deg` [deg], and for a range its
    `range_deg` [deg] from `reference` (one of `REFERENCES`).

    Raises:
        ValueError: an unknown class or reference, or a range without its bounds.
    """

    constraint: str
    tolerance_deg: float = 0.0
    range_deg: tuple[float, float] | None = None
    reference: str | None = None

    def __post_init__(self) -> None:
        if self.constraint not in CONSTRAINTS:
            raise ValueError(f"unknown normal constraint {self.constraint!r}; known: "
                             f"{', '.join(CONSTRAINTS)}")
        if self.constraint == "range" and (self.range_deg is None
                                           or self.reference not in REFERENCES):
            raise ValueError(f"a range normal needs range_deg and a reference in "
                             f"{', '.join(REFERENCES)}; got {self.range_deg} from "
                             f"{self.reference}")

    @classmethod
    def from_contract(cls, contract: Mapping[str, Any]) -> "NormalConstraint":
        """The constraint of a filled contract (its `normal:` mapping, as in
        skills/filled/**.yaml); a contract without one is `none`.

        Raises:
            ValueError: as the constructor.
        """
        normal = contract.get("normal") or {"constraint": "none"}
        bounds = normal.get("range_deg")
        return cls(str(normal["constraint"]), float(normal.get("tolerance_deg") or 0.0),
                   None if bounds is None else (float(bounds[0]), float(bounds[1])),
                   normal.get("reference"))

    def applies_to(self, label: str) -> bool:
        """Whether the keypoint `label` is checked (see the module docstring)."""
        if label in GRASP_CONTACTS:
            return label == CLOSING and self.constraint != "none" and \
                self._approach_tilt() < 90.0
        return self.constraint != "none"

    def measure(self, label: str, normals: Vector) -> tuple[Vector, Vector]:
        """The angles [deg] of `normals` (N x 3 unit vectors: for `grasp_right` the closing
        lines) for the keypoint `label`, and by how much [deg] each misses what it must be
        (at most 0: it passes). A zero row has no vector: NaN for both, never passing."""
        normals = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
        length = np.linalg.norm(normals, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            z = np.where(length > 0.5, normals[:, 2] / length, np.nan)
        from_z = np.degrees(np.arccos(np.clip(z, -1.0, 1.0)))
        above_plane = 90.0 - from_z
        tol = self.tolerance_deg
        if self.constraint == "none":
            return from_z, np.zeros(len(normals))  # every normal, or none, passes
        if label in GRASP_CONTACTS:
            angle = np.abs(above_plane)
            return angle, angle - (self._approach_tilt() + tol)
        if self.constraint == "upright":
            return from_z, from_z - tol
        if self.constraint == "horizontal":
            angle = np.abs(above_plane)
            return angle, angle - tol
        assert self.range_deg is not None  # a range (the constructor checked it)
        low, high = self.range_deg
        angle = from_z if self.reference == "world_z" else above_plane
        return angle, np.maximum(low - tol - angle, angle - high - tol)

    def check(self, label: str, normal: Vector | None) -> NormalCheck:
        """One keypoint's normal (None: it has none, which fails) measured for `label`."""
        vector = np.zeros(3) if normal is None else np.asarray(normal, dtype=np.float64)
        angle, excess = self.measure(label, vector.reshape(1, 3))
        return NormalCheck(float(angle[0]), bool(excess[0] <= 0.0))

    def describe(self, label: str) -> str:
        """What `label`'s vector must be, as a failure says it after "no candidate's":
        "normal is within 15° of upright"."""
        if label in GRASP_CONTACTS:
            limit = self._approach_tilt() + self.tolerance_deg
            return (f"closing line from grasp_left is within {limit:g}° of level, as "
                    f"{self._name()} grasp's must be")
        if self.constraint == "range" and self.range_deg is not None:
            low, high = self.range_deg
            return (f"normal is within {self.tolerance_deg:g}° of {low:g} .. {high:g}° "
                    f"from {self.reference}")
        return f"normal is within {self.tolerance_deg:g}° of {self.constraint}"

    def _name(self) -> str:
        """The class with its article: an upright, a horizontal, a 30 .. 60° from world_z."""
        if self.constraint == "range" and self.range_deg is not None:
            low, high = self.range_deg
            return f"a {low:g} .. {high:g}° from {self.reference}"
        return f"{'an' if self.constraint == 'upright' else 'a'} {self.constraint}"

    def _approach_tilt(self) -> float:
        """A grasp's approach angle [deg] from vertical, as `compile/grasp_pose.py` picks."""
        if self.constraint == "range" and self.range_deg is not None:
            middle = sum(self.range_deg) / 2.0
            return middle if self.reference == "world_z" else 90.0 - middle
        return 90.0 if self.constraint == "horizontal" else 0.0


#: No constraint: what a caller that passes none gets.
NO_CONSTRAINT = NormalConstraint("none")
