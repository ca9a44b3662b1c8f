"""The folding towel: a 10 x 10 vertex cloth lying flat; folded when an edge is within 3 cm
of its centre line."""

import math

import mujoco
import numpy as np
import pytest

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.success import EdgeFolded
from tests.sim.fixture_helpers import TABLE, shipped_scene, verdict

N = 10
SPACING = 0.024
CENTRE_X = 0.42            # functional_fold.yaml: the towel at (0.42, 0), yaw 0


def _vertex_address(scene: BuiltScene, k: int) -> int:
    body = scene.model.body(f"fold_towel_{k}").id
    return int(scene.model.jnt_qposadr[scene.model.body_jntadr[body]])


def _move_vertex(scene: BuiltScene, k: int, position: np.ndarray,
                 velocity: np.ndarray | None = None) -> None:
    """Puts vertex k at `position` [m] (its 3 slide joints along the world axes at yaw 0)."""
    body = scene.model.body(f"fold_towel_{k}").id
    address = _vertex_address(scene, k)
    scene.data.qpos[address:address + 3] = position - scene.model.body_pos[body]
    dof = scene.model.jnt_dofadr[scene.model.body_jntadr[body]]
    scene.data.qvel[dof:dof + 3] = 0.0 if velocity is None else velocity


def _fold_near_edge(scene: BuiltScene, gap: float, lift: float) -> None:
    """Mirrors the near rows about the line that lands the near edge `gap` [m] short of the
    centre line, `lift` [m] above the cloth (a fold, set directly)."""
    vertices = scene.data.flexvert_xpos.copy()
    edge_x = CENTRE_X - (N - 1) / 2 * SPACING
    fold_x = (edge_x + CENTRE_X - gap) / 2
    for k, vertex in enumerate(vertices):
        if vertex[0] < fold_x:
            _move_vertex(scene, k, np.array([2 * fold_x - vertex[0], vertex[1],
                                             vertex[2] + lift]))
    mujoco.mj_forward(scene.model, scene.data)


def test_the_fixture_data() -> None:
    spec = load_object_library().get("fold_towel")
    assert spec.cloth is not None and spec.cloth.count >= 10
    assert spec.cloth.spacing < 0.03          # the criterion spans more than one spacing


def test_the_towel_lies_flat_and_is_not_folded() -> None:
    scene = shipped_scene("functional_fold")
    scene.settle(1.0)
    z = scene.data.flexvert_xpos[:, 2]
    assert np.all(np.abs(z - (TABLE + 0.003)) < 0.001)
    for edge in ("near", "far", "left", "right"):
        result = EdgeFolded("fold_towel", edge).evaluate(scene)
        assert verdict(result) == (False, pytest.approx(4.5 * SPACING, abs=0.002)), edge
    assert not scene.spec.success[0].predicate.evaluate(scene).passed


def test_the_vertex_grid_is_row_major_along_the_towel_x() -> None:
    scene = shipped_scene("functional_fold")
    grid = scene.data.flexvert_xpos.reshape(N, N, 3)
    assert np.allclose(np.diff(grid[:, :, 0], axis=0), SPACING)
    assert np.allclose(np.diff(grid[:, :, 1], axis=1), SPACING)


@pytest.mark.parametrize(("distance", "passed"), [(0.029, True), (0.031, False)])
def test_the_predicate_flips_at_three_centimetres(distance: float, passed: bool) -> None:
    scene = shipped_scene("functional_fold")
    lift = 0.006
    _fold_near_edge(scene, math.sqrt(distance ** 2 - lift ** 2), lift)
    near = EdgeFolded("fold_towel", "near").evaluate(scene)
    assert verdict(near) == (passed, pytest.approx(distance, abs=1e-6))
    best = EdgeFolded("fold_towel").evaluate(scene)
    assert best.measured == near.measured and "near edge" in best.detail
    assert not EdgeFolded("fold_towel", "far").evaluate(scene).passed


def test_carrying_the_edge_over_folds_the_cloth() -> None:
    # The near edge's vertices are carried on a half circle over the fold line to the centre
    # (a scripted stand-in for the gripper), then let go; the cloth falls where it is laid.
    scene = shipped_scene("functional_fold")
    scene.settle(0.2)
    edge = range(N)                                   # row 0: vertices k = 0 .. N-1
    start = scene.data.flexvert_xpos[:N].copy()
    radius = (N - 1) / 4 * SPACING
    fold_x = CENTRE_X - radius
    steps = round(1.2 / scene.model.opt.timestep)
    for step in range(1, steps + 1):
        theta = math.pi * step / steps
        rate = math.pi / (steps * scene.model.opt.timestep)
        for k in edge:
            target = np.array([fold_x - radius * math.cos(theta), start[k, 1],
                               start[k, 2] + radius * math.sin(theta) + 0.008 * step / steps])
            velocity = np.array([radius * math.sin(theta), 0.0, radius * math.cos(theta)])
            _move_vertex(scene, k, target, velocity * rate)
        mujoco.mj_step(scene.model, scene.data)
    scene.settle(0.6)
    result = EdgeFolded("fold_towel", "near").evaluate(scene)
    assert result.passed, str(result)
    assert scene.data.flexvert_xpos[:N, 2].max() < TABLE + 0.02     # lying on the cloth
    assert not EdgeFolded("fold_towel", "far").evaluate(scene).passed
