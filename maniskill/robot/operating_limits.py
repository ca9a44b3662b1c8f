"""Limits at two levels: the URDF's hard (motor) limits and the operating limits for timing."""

from dataclasses import dataclass


@dataclass(frozen=True)
class HardLimits:
    """One joint's motor limits from the URDF: position [rad or m], velocity, effort."""

    lower: float
    upper: float
    velocity: float
    effort: float


@dataclass(frozen=True)
class GroupRate:
    """A joint group's operating velocity [rad/s or m/s] and acceleration [rad/s² or m/s²]."""

    velocity: float
    acceleration: float


@dataclass(frozen=True)
class OperatingLimits:
    """What trajectory timing may use: per-group rates times `speed_scale`, and a margin.

    `speed_scale` in (0, 1] multiplies both velocity and acceleration; `position_margin`
    [rad] is kept from each revolute joint's hard position limits.
    """

    speed_scale: float
    position_margin: float
    groups: dict[str, GroupRate]

    def velocity(self, group: str) -> float:
        """The scaled velocity limit [rad/s or m/s] of `group` (a key of `groups`)."""
        return self.groups[group].velocity * self.speed_scale

    def acceleration(self, group: str) -> float:
        """The scaled acceleration limit [rad/s² or m/s²] of `group` (a key of `groups`)."""
        return self.groups[group].acceleration * self.speed_scale
