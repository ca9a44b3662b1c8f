"""Class tables made numeric: an offset class scaled by an object dimension, a tolerance
class, each sampled uniformly with the run's seed (the paper's section IV-F)."""

from dataclasses import dataclass

import numpy as np

from maniskill.exceptions import CompileError
from maniskill.library import OffsetClass, ToleranceClass


@dataclass(frozen=True)
class OffsetRange:
    """An offset class on one object: [low, high] [m], after floor and ceiling."""

    offset_class: str
    scale_m: float
    low_m: float
    high_m: float


def offset_range(offset_class: OffsetClass, scale_m: float, what: str) -> OffsetRange:
    """`offset_class`'s fraction range times `scale_m`, clamped to its floor and ceiling.

    Raises:
        CompileError: the scale reference is zero, negative or not finite (`what` names it).
    """
    if not np.isfinite(scale_m) or scale_m <= 0.0:
        raise CompileError(f"scale reference {what} is {scale_m!r} m; it must be a positive length")
    low, high = (
        min(max(f * scale_m, offset_class.floor_m), offset_class.ceiling_m)
        for f in offset_class.fraction
    )
    return OffsetRange(offset_class.name, scale_m, low, high)


def sample_offset(offset: OffsetRange, rng: np.random.Generator) -> float:
    """An offset [m] drawn uniformly from the range."""
    return float(rng.uniform(offset.low_m, offset.high_m))


def sample_tolerance(tolerance: ToleranceClass, rng: np.random.Generator) -> tuple[float, float]:
    """(position [m], orientation [deg]) drawn uniformly from the class's ranges."""
    return (
        float(rng.uniform(*tolerance.position_m)),
        float(rng.uniform(*tolerance.orientation_deg)),
    )
