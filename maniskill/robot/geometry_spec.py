"""The primitive shapes the generated descriptions give each link [m]."""

from dataclasses import dataclass


@dataclass(frozen=True)
class BoxSpec:
    """A box: `center` and `half` sizes [m] in its link's frame."""

    center: tuple[float, float, float]
    half: tuple[float, float, float]


@dataclass(frozen=True)
class FingerPadSpec:
    """The box of each finger: from `start` to `end` along the approach axis (x) of the
    finger frame, `thickness` across the jaw (y), `height` (z) [m]; `friction` the sliding
    friction coefficient of its contacts."""

    start: float
    end: float
    thickness: float
    height: float
    friction: float

    @property
    def middle(self) -> float:
        """The pad's centre along the approach axis [m] (finger frame)."""
        return (self.start + self.end) / 2.0


@dataclass(frozen=True)
class GeometrySpec:
    """Per link (full names): a capsule radius (`bones`) or boxes; wheels; finger pads."""

    bones: dict[str, float]
    boxes: dict[str, tuple[BoxSpec, ...]]
    wheel_width: float
    finger_pad: FingerPadSpec
