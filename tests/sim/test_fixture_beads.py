"""The bead cup: ten free beads on its floor; poured into the box when 80 % are in it."""

import numpy as np
import pytest

from maniskill.sim.objects.fixture_mjcf import bead_body
from maniskill.sim.success import BeadsInTarget
from tests.sim.fixture_helpers import TABLE, body_ids, set_free_body, shipped_scene, verdict
from tests.sim.scene_helpers import penetrations

BOX = (0.45, -0.22)        # functional_pour.yaml's fixed box, yaw 0: 14 x 18 cm inside


def _into_box(count: int) -> list[tuple[float, float, float]]:
    spots = [(BOX[0] + dx, BOX[1] + dy, TABLE + 0.015)
             for dx in (-0.04, 0.0, 0.04) for dy in (-0.06, -0.02, 0.02, 0.06)]
    return spots[:count]


def test_the_beads_rest_in_the_cup() -> None:
    scene = shipped_scene("functional_pour", seed=2)
    cup = scene.instance("bead_cup")
    beads = tuple(bead_body("bead_cup", k) for k in range(10))
    assert set(beads) <= set(cup.bodies) and "bead_cup/bead/9" in cup.geoms
    assert penetrations(scene) == []
    start = scene.data.xpos[body_ids(scene, beads)].copy()
    scene.settle(1.0)
    end = scene.data.xpos[body_ids(scene, beads)]
    assert np.abs(end - start).max() < 0.004     # the 2 mm drop of the cup, and a 0.5 mm gap
    centre = scene.data.xpos[scene.model.body("bead_cup").id]
    assert np.hypot(*(end - centre)[:, :2].T).max() < 0.041      # inside the cup's wall
    result = BeadsInTarget("bead_cup", "brown_box").evaluate(scene)
    assert verdict(result) == (False, 0.0)


@pytest.mark.parametrize(("inside", "passed"), [(10, True), (8, True), (7, False)])
def test_the_predicate_counts_the_beads_in_the_box(inside: int, passed: bool) -> None:
    scene = shipped_scene("functional_pour")
    for k, spot in enumerate(_into_box(inside)):
        set_free_body(scene, bead_body("bead_cup", k), spot)
    scene.settle(0.5)        # they stay where they were put, on the box's floor
    result = scene.spec.success[0].predicate.evaluate(scene)
    assert verdict(result) == (passed, pytest.approx(inside / 10))
    assert (result.threshold, result.unit, result.comparison) == (0.8, "fraction", ">=")
    assert result.detail == f"{inside} of 10 beads of 'bead_cup' inside 'brown_box'"
