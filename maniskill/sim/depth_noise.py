"""A D405-like depth noise model: error growing with distance squared, and dropped pixels.

Stereo depth comes from disparity, z = f·B / d, so a disparity error s_d [px] gives a depth
error s_z = z² · s_d / (f·B): it grows with the distance squared. For the D405 (baseline
B = 18 mm, depth at 1280x720 with an 87 deg horizontal field of view, f ≈ 640 / tan(43.5°)
≈ 675 px) and a sub-pixel matching error of about 0.1 px (a plausible figure for a
well-textured scene, not a vendor specification), s_d / (f·B) ≈ 0.0082 m⁻¹; the default
`sigma_per_m2` rounds it up to 0.01 m⁻¹: sigma = 0.1 mm at 0.1 m, 0.9 mm at 0.3 m, 2.5 mm at
0.5 m. Stereo cameras also return no depth at some pixels: a random fraction anywhere and,
more often, along depth edges (occlusion boundaries, where only one imager sees the
surface). Dropped pixels read `fill` (0.0 by default, as a RealSense reports "no depth").

The model is off unless a `DepthNoise` is passed to the camera rig; it is pure numpy and
seeded through the generator it is given.
"""

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.sim.camera_errors import CaptureSettingError


@dataclass(frozen=True)
class DepthNoise:
    """`sigma_per_m2` [1/m]: the depth error's standard deviation is `sigma_per_m2 · z²`
    [m] at depth z [m]; `dropout` (0..1): the fraction of pixels dropped anywhere; pixels
    whose depth differs from a 4-neighbour's by more than `edge_jump` [m] are dropped with
    probability `edge_dropout` (0..1); dropped pixels read `fill` [m] (0.0 or NaN).

    Raises:
        CaptureSettingError: a negative sigma or jump, or a probability outside 0..1.
    """

    sigma_per_m2: float = 0.01
    dropout: float = 0.002
    edge_jump: float = 0.02
    edge_dropout: float = 0.5
    fill: float = 0.0

    def __post_init__(self) -> None:
        if not self.sigma_per_m2 >= 0.0:
            raise CaptureSettingError("sigma_per_m2", self.sigma_per_m2, ">= 0 [1/m]")
        if not self.edge_jump > 0.0:
            raise CaptureSettingError("edge_jump", self.edge_jump, "> 0 [m]")
        for name in ("dropout", "edge_dropout"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise CaptureSettingError(name, value, "0..1")
        if not (self.fill == 0.0 or math.isnan(self.fill)):
            raise CaptureSettingError("fill", self.fill, "0.0 or NaN")

    def sigma(self, depth: float) -> float:
        """The depth error's standard deviation [m] at `depth` [m]."""
        return self.sigma_per_m2 * depth * depth

    def edges(self, depth: NDArray[np.float32]) -> NDArray[np.bool_]:
        """Pixels whose depth jumps by more than `edge_jump` [m] to a 4-neighbour (pixels
        without depth count as far: 0 next to a surface is an edge too)."""
        z = np.where(depth > 0.0, depth, np.inf).astype(np.float64)
        edge = np.zeros(depth.shape, dtype=bool)
        with np.errstate(invalid="ignore"):
            vertical = ~(np.abs(z[1:, :] - z[:-1, :]) <= self.edge_jump)
            horizontal = ~(np.abs(z[:, 1:] - z[:, :-1]) <= self.edge_jump)
        both_far = np.isinf(z)
        vertical &= ~(both_far[1:, :] & both_far[:-1, :])
        horizontal &= ~(both_far[:, 1:] & both_far[:, :-1])
        edge[1:, :] |= vertical
        edge[:-1, :] |= vertical
        edge[:, 1:] |= horizontal
        edge[:, :-1] |= horizontal
        return edge & (depth > 0.0)

    def apply(self, depth: NDArray[np.float32], rng: np.random.Generator
              ) -> NDArray[np.float32]:
        """A noisy copy of `depth` (H x W [m], 0 = no depth): Gaussian error of sigma = a·z² on
        every valid pixel, then random and edge dropouts set to `fill`."""
        valid = depth > 0.0
        z = depth.astype(np.float64)
        noisy = z + rng.standard_normal(depth.shape) * self.sigma_per_m2 * z * z
        dropped = rng.random(depth.shape) < self.dropout
        dropped |= self.edges(depth) & (rng.random(depth.shape) < self.edge_dropout)
        result = np.where(valid & ~dropped & (noisy > 0.0), noisy, self.fill)
        out: NDArray[np.float32] = result.astype(np.float32)
        return out
