"""Long-horizon tasks: a sequence of goals, reached in order and latched."""

from maniskill.sim.success import Sequence, SuccessProgress
from tests.sim.fixture_helpers import TABLE, set_free_body, shipped_scene


def test_task_c_counts_goals_that_a_later_step_undoes() -> None:
    scene = shipped_scene("long_horizon_task_c", seed=4)
    sequence = scene.spec.success[0].predicate
    assert isinstance(sequence, Sequence)
    progress = SuccessProgress.start(sequence).advance(scene)
    assert progress.done == 0 and not progress.result().passed
    cup = scene.data.xpos[scene.model.body("black_cup").id].copy()
    set_free_body(scene, "yellow_lego", (cup[0], cup[1], TABLE + 0.01))
    progress = progress.advance(scene)
    assert progress.done == 1
    assert progress.result().detail == "next: step 2, in_target"
    set_free_body(scene, "blue_lego", (cup[0], cup[1], TABLE + 0.04))
    bowl = scene.data.xpos[scene.model.body("red_bowl").id].copy()
    set_free_body(scene, "red_lego", (bowl[0], bowl[1], TABLE + 0.01))
    progress = progress.advance(scene)
    assert progress.done == 3
    # The pour: both bricks leave the cup for the box; then the bowl goes into the box too.
    box = scene.data.xpos[scene.model.body("brown_box").id].copy()
    set_free_body(scene, "yellow_lego", (box[0] - 0.04, box[1] - 0.05, TABLE + 0.01))
    set_free_body(scene, "blue_lego", (box[0] - 0.04, box[1] + 0.05, TABLE + 0.01))
    progress = progress.advance(scene)
    assert progress.done == 5
    set_free_body(scene, "red_bowl", (box[0] + 0.02, box[1], TABLE + 0.006))
    set_free_body(scene, "red_lego", (box[0] + 0.02, box[1], TABLE + 0.015))
    result = progress.advance(scene).result()
    assert result.passed and (result.measured, result.threshold) == (6.0, 6.0)
    assert not sequence.evaluate(scene).passed       # at the end the cup holds nothing


def test_steps_out_of_order_do_not_count() -> None:
    scene = shipped_scene("long_horizon_stack_cones", seed=1)
    sequence = scene.spec.success[0].predicate
    blue = scene.data.xpos[scene.model.body("blue_cone").id].copy()
    set_free_body(scene, "yellow_cone", (blue[0], blue[1], blue[2] + 0.02))
    progress = SuccessProgress.start(sequence).advance(scene)
    assert progress.done == 0           # yellow on blue, but blue is not on orange yet
    result = sequence.evaluate(scene)
    assert (result.passed, result.measured) == (False, 1.0)
    assert result.detail.startswith("1: cone_stacked failed")
