"""Choosing the torso posture a program is compiled in, from its grounded keypoints."""

from dataclasses import replace

import numpy as np

from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import TORSO_SKILL, ProgramCompiler
from maniskill.compile.torso_posture import TorsoPostureChooser
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.compile.world_state import WorldState
from maniskill.fill.filler import request_for_step
from maniskill.library import SkillLibrary
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder, grounded, side_contacts, side_grasp_request
from tests.compile.test_program_compiler import top_grasp


def far_top_grasp(library: SkillLibrary, index: int = 0) -> GroundedStep:
    """A top-down grasp of a brick far out, 0.62 m in front and 0.3 m to the right: only the
    chest leaned forward (home, and lean_2 a third of the way up) gets a tool down there."""
    brick = cylinder("red_lego", 0.62, -0.30, 0.02, 0.05)
    request = request_for_step(library, "Grasp", brick.name, meta="Pick")
    return grounded(library, request, top_grasp(brick), brick, index=index)


def near_side_grasp(library: SkillLibrary, index: int = 0) -> GroundedStep:
    """A side grasp (level tool) of a carton 0.5 m in front, 0.1 m to the right, near the
    table: only the lowered, upright torso brings a level tool there."""
    can = cylinder("juice carton", 0.50, -0.10, 0.03, 0.10)
    request = side_grasp_request(library, can.name)
    return grounded(library, request, side_contacts(can, 0.05), can, index=index)


def _chooser(library: SkillLibrary, model: RobotModel) -> TorsoPostureChooser:
    return ProgramCompiler(library, model).postures


def test_the_robot_offers_home_first_and_the_lowered_upright_posture(model: RobotModel) -> None:
    postures = model.spec.torso_postures
    assert list(postures) == ["home", "lean_2", "lean_1", "upright", "tall"]
    assert postures["home"] == tuple(model.home[list(model.group_indices("torso"))])
    assert postures["upright"] == (-0.77, 1.57, 0.80)
    torso = list(model.group_indices("torso"))
    floor = min(model.tcp_pose(model.home, arm).position[2] for arm in ("left", "right"))
    for values in postures.values():
        q = model.home.copy()
        for fraction in np.linspace(0.0, 1.0, 11):
            q[torso] = model.home[torso] + fraction * (np.array(values) - model.home[torso])
            assert model.self_collisions(q) == ()
            # On the way there, with the arms still, both tools stay above home's.
            for arm in ("left", "right"):
                assert model.tcp_pose(q, arm).position[2] >= floor - 1e-9


def test_a_side_grasp_only_the_lowered_torso_reaches_chooses_it(
    library: SkillLibrary, model: RobotModel
) -> None:
    choice = _chooser(library, model).choose([near_side_grasp(library)], WorldState.at_start(model))
    assert choice.posture == "upright"
    assert {s.posture: s.reached for s in choice.scores} == {
        "home": 0, "lean_2": 0, "lean_1": 0, "upright": 1, "tall": 0}
    assert choice.why.startswith("upright reaches 1 of 1 steps at cost ")
    assert choice.why.endswith("s (others: home 0, lean_2 0, lean_1 0, tall 0)")


def test_a_far_top_down_grasp_only_home_reaches_keeps_home(
    library: SkillLibrary, model: RobotModel
) -> None:
    compiler = ProgramCompiler(library, model)
    two = {name: model.spec.torso_postures[name] for name in ("home", "upright")}
    chooser = TorsoPostureChooser(library, model, compiler.instantiator, postures=two)
    choice = chooser.choose([far_top_grasp(library)], WorldState.at_start(model))
    assert choice.posture == "home"
    assert [(s.posture, s.reached) for s in choice.scores] == [("home", 1), ("upright", 0)]
    assert choice.scores[1].missed == ("step 0 (Grasp)",)
    # With every posture: lean_2 reaches it too, and home, already there, is cheaper; the
    # tall torso does not reach that far down.
    every = compiler.postures.choose([far_top_grasp(library)], WorldState.at_start(model))
    assert every.posture == "home"
    assert [s.reached for s in every.scores] == [1, 1, 0, 0, 0]


def test_the_choice_counts_every_step_and_is_deterministic(
    library: SkillLibrary, model: RobotModel
) -> None:
    steps = [near_side_grasp(library, 0), far_top_grasp(library, 1)]
    world = WorldState.at_start(model)
    first = _chooser(library, model).choose(steps, world)
    again = _chooser(library, model).choose(steps, world)
    assert first.as_dict() == again.as_dict()
    reached = {s.posture: s.reached for s in first.scores}
    # Each posture reaches one of the two at most: the cheapest of those reaching one wins.
    assert max(reached.values()) == 1
    best = min((s for s in first.scores if s.reached == 1), key=lambda s: s.cost)
    assert first.posture == best.posture


def test_the_compiler_moves_the_torso_first_with_both_arms_still(
    library: SkillLibrary, model: RobotModel
) -> None:
    program = ProgramCompiler(library, model).compile([near_side_grasp(library)])
    assert program.posture is not None and program.posture.posture == "upright"
    move, grasp = program.steps
    assert move.torso and move.parking and move.plan.skill == TORSO_SKILL
    assert move.compiled.trajectory.joint_names == model.group("torso")
    np.testing.assert_allclose(move.compiled.trajectory.positions[-1], (-0.77, 1.57, 0.80))
    assert move.compiled.trajectory.duration > 0.0
    # The grasp starts where the move ended: the torso there, the arms where they were.
    start = grasp.compiled.path.start
    np.testing.assert_allclose(start[list(model.group_indices("torso"))], (-0.77, 1.57, 0.80))
    arms = list(model.group_indices("left_arm")) + list(model.group_indices("right_arm"))
    np.testing.assert_allclose(start[arms], model.home[arms])
    assert grasp.step.skill == "Grasp"


def test_a_world_that_holds_a_posture_keeps_it(library: SkillLibrary, model: RobotModel) -> None:
    world = WorldState.at_start(model).with_posture(model, "home")
    brick = cylinder("red_lego", 0.45, 0.20, 0.02, 0.05)
    request = request_for_step(library, "Grasp", brick.name, meta="Pick")
    step = grounded(library, request, top_grasp(brick), brick)
    program = ProgramCompiler(library, model).compile([step], world)
    assert program.posture is None
    assert [s.step.skill for s in program.steps] == ["Grasp"]


def test_a_line_that_may_end_early_is_reached_where_it_may_end(
        library: SkillLibrary, model: RobotModel) -> None:
    # A withdraw 0.9 m out along the tool's x: out of reach; its least pose, 3 cm out, is not.
    chooser = _chooser(library, model)
    tcp = model.tcp_pose(model.home, "left")
    far = Pose("tcp", "base_link", tcp.position + tcp.rotation[:, 0] * 0.9, tcp.rotation)
    least = Pose("tcp", "base_link", tcp.position + tcp.rotation[:, 0] * 0.03, tcp.rotation)
    withdraw = Waypoint("withdraw", far, 0.01, 5.0, "linear", least_pose=least)
    shoulder = model.frame_pose(model.home, "left_arm_link1").position

    def reached(waypoint: Waypoint) -> bool:
        plan = CartesianPlan(0, "Release", "left", (waypoint,))
        return chooser._waypoints(plan, "left", model.home, shoulder) is not None

    assert reached(withdraw)
    assert not reached(replace(withdraw, least_pose=None))
