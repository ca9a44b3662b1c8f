"""The records of the functional tasks' fixtures: what moves on a library object, and when a
success predicate counts it as done.

A fixture rides on an ordinary library instance (its shape gives the geometry):

- `ScrewCapSpec`: the part (a cap) turns on a hinge about the object's vertical axis, held by
  joint friction; it counts as unscrewed past `unscrew_angle`.
- `PushButtonSpec`: the part (a button cap) slides down on a preloaded spring; it counts as
  pressed past `pressed_depth`.
- `BeadsSpec`: small free spheres lying on the bottom of a cup.

Screw caps and push buttons are mounted on the table (their object has no free joint).
"""

from dataclasses import dataclass

#: The fixture kinds by their YAML name.
FIXTURE_KINDS = ("screw_cap", "push_button", "beads")
#: One wrist turn reaches this without regrasping [deg]: the largest unscrew angle allowed.
MAX_UNSCREW_ANGLE_DEG = 120.0


@dataclass(frozen=True)
class ScrewCapSpec:
    """A cap `part` on a hinge about the object's +z axis (through its origin).

    Positive angles turn it counter-clockwise seen from above (a right-hand thread loosens).
    `part_mass` [kg], `unscrew_angle` [rad] (≤ 120 deg), `frictionloss` [N m] (dry friction
    of the thread), `damping` [N m s/rad], `armature` [kg m^2].
    """

    part: str
    part_mass: float
    unscrew_angle: float
    frictionloss: float
    damping: float
    armature: float

    @property
    def kind(self) -> str:
        """Its YAML name."""
        return "screw_cap"


@dataclass(frozen=True)
class PushButtonSpec:
    """A button `part` sliding down along the object's -z on a spring.

    `travel` [m] to the bottom stop, `pressed_depth` [m] (< travel) from which it counts as
    pressed, spring `stiffness` [N/m], `preload` [N] (the force holding it against its top
    stop at rest), `damping` [N s/m], `part_mass` [kg].
    """

    part: str
    part_mass: float
    travel: float
    pressed_depth: float
    stiffness: float
    preload: float
    damping: float

    @property
    def kind(self) -> str:
        """Its YAML name."""
        return "push_button"


@dataclass(frozen=True)
class BeadsSpec:
    """`count` beads, spheres of `radius` [m] and `mass` [kg] each, lying in one layer on the
    bottom of the cup (`positions`: their centres (x, y, z) [m] in the cup's frame)."""

    count: int
    radius: float
    mass: float
    rgba: tuple[float, float, float, float]
    positions: tuple[tuple[float, float, float], ...]

    @property
    def kind(self) -> str:
        """Its YAML name."""
        return "beads"


FixtureSpec = ScrewCapSpec | PushButtonSpec | BeadsSpec
