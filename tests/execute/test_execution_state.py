"""Φ: the runtime's state and the read-only world the compiler gets from it."""

import numpy as np

from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.execute.execution_state import ExecutionState
from maniskill.robot.robot_model import RobotModel

LEGO = ObjectGeometry("red_lego", np.array([[0.4, 0.0, 0.78], [0.42, 0.02, 0.8]]), {})


def test_the_world_carries_a_held_object_from_where_it_was_grounded(
    robot_model: RobotModel,
) -> None:
    home = robot_model.configuration()
    state = ExecutionState.initial(home, {"left": 0.0, "right": 0.0})
    state = state.with_grounded({"red_lego": LEGO}).with_grasp("left", "red_lego", 0.03)
    moved = home.copy()
    moved[robot_model.index(robot_model.group("left_arm")[0])] += 0.2
    state = state.with_measured(moved, {"left": 0.03, "right": 0.0}, {"left": 8.0, "right": 0.0})

    world = state.world(robot_model)
    assert world.free_arms() == ["right"] and world.arm_of("red_lego") == "left"
    held = world.held["red_lego"]
    np.testing.assert_allclose(held.grasped_at.matrix, robot_model.tcp_pose(home, "left").matrix)
    np.testing.assert_array_equal(world.q, moved)
    # The lego is seen where the moved tool now has it, not where it was grounded.
    motion = world.motion(robot_model, "red_lego")
    assert motion is not None
    expected = robot_model.tcp_pose(moved, "left").matrix @ np.linalg.inv(held.grasped_at.matrix)
    np.testing.assert_allclose(motion.matrix, expected)


def test_nothing_held_gives_a_world_with_both_arms_free(robot_model: RobotModel) -> None:
    state = ExecutionState.initial(robot_model.configuration(), {"left": 0.0, "right": 0.0})
    world = state.world(robot_model)
    assert world.free_arms() == ["left", "right"] and dict(world.held) == {}
