"""In/on target and cone stacking, on simple placements set directly."""

import pytest

from maniskill.sim.success import ConeStacked, InTarget, PredicateWorldError
from tests.sim.fixture_helpers import TABLE, placed_scene, set_free_body, verdict


@pytest.mark.parametrize("container", ["brown_box", "black_cup", "red_bowl"])
def test_a_brick_in_the_container_passes_beside_or_above_it_fails(container: str) -> None:
    scene = placed_scene((container, 0.42, 0.0), ("yellow_lego", 0.42, 0.3))
    predicate = InTarget("yellow_lego", container)
    assert verdict(predicate.evaluate(scene))[0] is False
    set_free_body(scene, "yellow_lego", (0.42, 0.0, TABLE + 0.01))
    scene.settle(0.5)
    result = predicate.evaluate(scene)
    assert result.passed and result.measured < -0.005, str(result)
    assert (result.threshold, result.unit, result.comparison) == (0.0, "m", "<=")
    set_free_body(scene, "yellow_lego", (0.42, 0.0, TABLE + 0.2))     # carried above it
    assert not predicate.evaluate(scene).passed
    set_free_body(scene, "yellow_lego", (0.42, 0.12, TABLE + 0.01))   # next to it
    assert not predicate.evaluate(scene).passed


def test_the_hollow_follows_the_target_when_it_moves() -> None:
    scene = placed_scene(("brown_box", 0.45, -0.22), ("red_lego", 0.42, 0.2))
    set_free_body(scene, "brown_box", (0.40, 0.1, TABLE + 0.001))
    set_free_body(scene, "red_lego", (0.40, 0.1, TABLE + 0.01))
    assert InTarget("red_lego", "brown_box").evaluate(scene).passed


def test_the_box_boundary_is_the_middle_of_its_wall() -> None:
    scene = placed_scene(("brown_box", 0.42, 0.0), ("yellow_lego", 0.42, 0.3))
    half_y = 0.09 - 0.0025          # 18 cm box, 5 mm wall
    origin = scene.data.xpos[scene.model.body("brown_box").id]
    for dy, passed in ((half_y - 0.001, True), (half_y + 0.001, False)):
        brick = scene.model.body("yellow_lego").id
        offset = scene.data.xipos[brick] - scene.data.xpos[brick]
        set_free_body(scene, "yellow_lego", (origin[0] - offset[0], origin[1] + dy - offset[1],
                                             origin[2] + 0.03 - offset[2]))
        result = InTarget("yellow_lego", "brown_box").evaluate(scene)
        assert verdict(result) == (passed, pytest.approx(dy - half_y, abs=1e-9))


def test_in_target_needs_a_container() -> None:
    scene = placed_scene(("penguin", 0.42, 0.0), ("yellow_lego", 0.42, 0.3))
    with pytest.raises(PredicateWorldError, match=r"^success predicate 'in_target': the world "
                       r"has no 'container 'penguin''; it has: none$"):
        InTarget("yellow_lego", "penguin").evaluate(scene)



@pytest.mark.parametrize(("offset", "passed"), [(0.014, True), (0.016, False)])
def test_stacking_flips_at_one_and_a_half_centimetres(offset: float, passed: bool) -> None:
    scene = placed_scene(("orange_cone", 0.42, 0.0), ("blue_cone", 0.42, 0.3))
    base = scene.data.xpos[scene.model.body("orange_cone").id].copy()
    set_free_body(scene, "blue_cone", (base[0] + offset, base[1], base[2] + 0.02))
    result = ConeStacked("blue_cone", "orange_cone").evaluate(scene)
    assert verdict(result) == (passed, pytest.approx(offset, abs=1e-9))
    assert (result.threshold, result.unit) == (0.015, "m")


def test_a_cone_nested_by_physics_counts_and_one_beside_does_not() -> None:
    scene = placed_scene(("orange_cone", 0.42, 0.0), ("blue_cone", 0.42, 0.3))
    predicate = ConeStacked("blue_cone", "orange_cone")
    assert not predicate.evaluate(scene).passed
    set_free_body(scene, "blue_cone", (0.42, 0.0, TABLE + 0.045))
    scene.settle(1.5)
    result = predicate.evaluate(scene)
    assert result.passed and result.measured < 0.005, str(result)
    assert not ConeStacked("orange_cone", "blue_cone").evaluate(scene).passed   # upside down
