"""The compiler's world: a read-only copy of Φ that look-ahead turns into new states."""

import numpy as np
import pytest

from maniskill.compile.program_compiler import ProgramCompiler
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.library import SkillLibrary
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder
from tests.compile.test_program_compiler import pick_and_place


def test_a_world_cannot_be_changed_in_place(model: RobotModel) -> None:
    world = WorldState.at_start(model)
    with pytest.raises(ValueError, match="read-only"):
        world.q[0] = 1.0
    with pytest.raises(TypeError):
        world.held["cup"] = HeldObject("left", model.tcp_pose(world.q, "left"),
                                       cylinder("cup", 0.4, 0.0, 0.03, 0.06))  # type: ignore[index]


def test_compiling_leaves_the_world_it_was_given_as_it_was(
    library: SkillLibrary, model: RobotModel
) -> None:
    lego = cylinder("red lego", 0.42, 0.15, 0.02, 0.04)
    bowl = cylinder("red bowl", 0.40, 0.0, 0.07, 0.06)
    world = WorldState.at_start(model)
    program = ProgramCompiler(library, model).compile(pick_and_place(library, lego, bowl), world)
    assert len(program.steps) == 4
    np.testing.assert_array_equal(world.q, model.configuration())
    assert dict(world.held) == {} and dict(world.placed) == {}
    assert not np.allclose(program.final, world.q)


def test_a_held_object_moves_with_the_tool_and_stays_where_it_is_let_go(
    model: RobotModel,
) -> None:
    cup = cylinder("cup", 0.42, -0.15, 0.03, 0.06)
    start = WorldState.at_start(model, holding={"cup": "right"}, steps=())
    assert start.free_arms() == ["left"] and start.arm_of("cup") == "right"
    # Without a step grounding it, the held cup is a point at the tool.
    np.testing.assert_allclose(start.held["cup"].geometry.points[0],
                               model.tcp_pose(start.q, "right").position)
    tool = model.tcp_pose(start.q, "right")
    world = WorldState(start.q, {"cup": HeldObject("right", tool, cup)})
    raised = tool.matrix.copy()
    raised[2, 3] += 0.05  # the tool 5 cm higher when it opens
    released = world.after_release("cup", Pose.from_matrix("base_link", "base_link", raised))
    assert released.free_arms() == ["left", "right"]
    motion = released.motion(model, "cup")
    assert motion is not None
    shift = motion.apply(cup.points) - cup.points
    np.testing.assert_allclose(shift, np.tile([0.0, 0.0, 0.05], (len(cup.points), 1)), atol=1e-12)
    # Let go over a target, it belongs to the target from then on: no obstacle, no motion.
    into = world.over_target("cup").after_release("cup", tool)
    assert into.placed["cup"] is None and into.motion(model, "cup") is None
