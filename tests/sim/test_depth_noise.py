"""The D405-like depth noise: seeded, its error grows with depth squared, and it drops
pixels at random and along depth edges."""

import math

import numpy as np
import pytest

from maniskill.sim.camera_errors import CaptureSettingError
from maniskill.sim.depth_noise import DepthNoise


def _plane(depth: float, size: int = 200) -> np.ndarray:
    return np.full((size, size), depth, dtype=np.float32)


def test_error_grows_with_depth_squared() -> None:
    noise = DepthNoise(dropout=0.0, edge_dropout=0.0)
    rng = np.random.default_rng(0)
    measured = {}
    for z in (0.1, 0.2, 0.4):
        noisy = noise.apply(_plane(z), rng)
        error = noisy.astype(float) - z
        measured[z] = float(error.std())
        assert abs(float(error.mean())) < 0.1 * measured[z]  # unbiased
        assert measured[z] == pytest.approx(noise.sigma(z), rel=0.05)
    assert noise.sigma(0.5) == pytest.approx(0.0025)
    # Doubling the depth quadruples the error.
    assert measured[0.2] / measured[0.1] == pytest.approx(4.0, rel=0.08)
    assert measured[0.4] / measured[0.2] == pytest.approx(4.0, rel=0.08)


def test_seeded_and_off_means_exact() -> None:
    depth = _plane(0.3)
    first = DepthNoise().apply(depth, np.random.default_rng(3))
    second = DepthNoise().apply(depth, np.random.default_rng(3))
    np.testing.assert_array_equal(first, second)
    exact = DepthNoise(sigma_per_m2=0.0, dropout=0.0, edge_dropout=0.0)
    np.testing.assert_array_equal(exact.apply(depth, np.random.default_rng(3)), depth)


def test_random_dropout_rate_and_fill() -> None:
    noise = DepthNoise(dropout=0.05, edge_dropout=0.0)
    noisy = noise.apply(_plane(0.3), np.random.default_rng(1))
    assert float((noisy == 0.0).mean()) == pytest.approx(0.05, abs=0.005)
    nan = DepthNoise(dropout=0.05, fill=math.nan).apply(_plane(0.3), np.random.default_rng(1))
    assert float(np.isnan(nan).mean()) == pytest.approx(0.05, abs=0.005)


def test_pixels_are_dropped_along_depth_edges() -> None:
    # A box top at 0.2 m in front of a table at 0.3 m: its outline is a depth edge.
    depth = _plane(0.3)
    depth[50:150, 50:150] = 0.2
    noise = DepthNoise(sigma_per_m2=0.0, dropout=0.0, edge_dropout=0.5)
    edges = noise.edges(depth)
    assert edges.sum() == (4 * 100 - 4) + 4 * 100  # the inner ring and the outer 4-neighbours
    assert edges[49, 60] and edges[50, 60] and not edges[51, 60] and not edges[10, 10]
    noisy = noise.apply(depth, np.random.default_rng(2))
    dropped = noisy == 0.0
    assert not dropped[~edges].any()
    assert float(dropped[edges].mean()) == pytest.approx(0.5, abs=0.06)
    # Pixels without depth stay without, and a hole's rim is an edge.
    depth[0:10, 0:10] = 0.0
    assert noise.edges(depth)[10, 5] and not noise.edges(depth)[5, 5]


@pytest.mark.parametrize(("settings", "message"), [
    ({"sigma_per_m2": -1.0}, "sigma_per_m2 = -1 is out of range; valid: >= 0 [1/m]"),
    ({"dropout": 1.5}, "dropout = 1.5 is out of range; valid: 0..1"),
    ({"edge_jump": 0.0}, "edge_jump = 0 is out of range; valid: > 0 [m]"),
    ({"fill": 1.0}, "fill = 1 is out of range; valid: 0.0 or NaN"),
])
def test_bad_settings(settings: dict[str, float], message: str) -> None:
    with pytest.raises(CaptureSettingError) as error:
        DepthNoise(**settings)
    assert str(error.value) == message
