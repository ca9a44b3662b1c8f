"""Compiling grounded programs: arm assignment by reachability, the held object carried along."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.program_compiler import ProgramCompiler, StepFailed
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.fill.filler import request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.synthetic_grounding import Cylinder, ground_program
from maniskill.plan.planner import plan_instruction
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder, grounded, side_grasp_request


def top_grasp(geometry: ObjectGeometry) -> list[GroundedKeypoint]:
    x, y, _ = geometry.centroid
    r = geometry.dimensions["diameter"] / 2.0
    z = geometry.top - 0.01
    return [
        GroundedKeypoint("grasp_left", [x, y + r, z]),
        GroundedKeypoint("grasp_right", [x, y - r, z]),
    ]


def grasp_step(
    library: SkillLibrary,
    obj: ObjectGeometry,
    index: int,
    contacts: list[GroundedKeypoint] | None = None,
    meta: str = "Pick",
) -> GroundedStep:
    """Grasp `obj` (top-down unless `contacts` are given) as step `index` of `meta`."""
    return grounded(
        library,
        request_for_step(library, "Grasp", obj.name, meta=meta),
        top_grasp(obj) if contacts is None else contacts,
        obj,
        index=index,
    )


def lift_step(library: SkillLibrary, obj: ObjectGeometry, index: int) -> GroundedStep:
    """Pick's lift of `obj` as step `index`."""
    return grounded(
        library, request_for_step(library, "MoveTo", obj.name, meta="Pick"), [], obj, index=index
    )


def pick_and_place(
    library: SkillLibrary, obj: ObjectGeometry, target: ObjectGeometry, first: int = 0
) -> list[GroundedStep]:
    spot = GroundedKeypoint("target_point", [*target.centroid[:2], target.top])
    return [
        grounded(
            library,
            request_for_step(library, "Grasp", obj.name, meta="Pick"),
            top_grasp(obj),
            obj,
            index=first,
        ),
        grounded(
            library,
            request_for_step(library, "MoveTo", obj.name, meta="Pick"),
            [],
            obj,
            index=first + 1,
        ),
        grounded(
            library,
            request_for_step(library, "MoveTo", obj.name, meta="Place", target=target.name),
            [spot],
            obj,
            target,
            index=first + 2,
        ),
        grounded(
            library,
            request_for_step(library, "Release", obj.name, meta="Place"),
            [],
            obj,
            index=first + 3,
        ),
    ]


def lego_into_bowl(library: SkillLibrary) -> list[GroundedStep]:
    """The 40 mm red lego picked and placed into the red bowl, 15 cm to its right."""
    lego = cylinder("red lego", 0.42, 0.15, 0.02, 0.04)
    bowl = cylinder("red bowl", 0.40, 0.0, 0.07, 0.06)
    return pick_and_place(library, lego, bowl)


def test_pick_and_place_runs_on_one_arm_and_carries_the_object(
    library: SkillLibrary, model: RobotModel
) -> None:
    steps = lego_into_bowl(library)
    lego = steps[0].held
    assert lego is not None
    program = ProgramCompiler(library, model).compile(steps)
    assert [(s.step.skill, s.arm) for s in program.steps] == [
        ("Grasp", "left"),
        ("MoveTo", "left"),
        ("MoveTo", "left"),
        ("Release", "left"),
    ]
    # Later steps see the lego where the tool carried it, not where it was grounded.
    lifted = program.steps[2].step.held
    assert lifted is not None and lifted.points[:, 2].min() > lego.points[:, 2].min() + 0.03
    for before, after in zip(program.steps, program.steps[1:], strict=False):
        end = before.compiled.trajectory.positions[-1]
        start = after.compiled.trajectory.positions[0]
        np.testing.assert_allclose(start, end, atol=1e-9)
    events = [e.action for s in program.steps for e in s.compiled.trajectory.gripper_events]
    assert events == ["open", "close", "open"]


def test_an_arm_that_holds_something_is_not_free(library: SkillLibrary, model: RobotModel) -> None:
    cup = cylinder("cup", 0.42, -0.15, 0.03, 0.06)
    lego = cylinder("lego", 0.40, 0.0, 0.02, 0.04)
    steps = [grasp_step(library, cup, 0), lift_step(library, cup, 1), grasp_step(library, lego, 2)]
    program = ProgramCompiler(library, model).compile(steps)
    # The right arm keeps the cup; the lego goes to the left arm, the right arm not in its way.
    assert [(s.arm, s.parking) for s in program.steps] == [
        ("right", False),
        ("right", False),
        ("left", False),
    ]


def test_no_free_arm_is_a_clear_error(library: SkillLibrary, model: RobotModel) -> None:
    far = cylinder("far cup", 0.95, 0.0, 0.03, 0.06)
    step = grounded(
        library, request_for_step(library, "Grasp", "far cup", meta="Pick"), top_grasp(far), far
    )
    with pytest.raises(StepFailed) as caught:
        ProgramCompiler(library, model).compile([step])
    assert caught.value.exit_code == 2
    message = str(caught.value)
    assert message.startswith(
        "step 0 (Grasp) failed: no free arm can do it on far cup and the steps that keep that "
        "object; left: step 0 (Grasp): IK failed"
    )
    assert "; right: step 0 (Grasp): IK failed" in message


def test_the_same_seed_compiles_the_same_trajectories(
    library: SkillLibrary, model: RobotModel
) -> None:
    steps = lego_into_bowl(library)
    a = ProgramCompiler(library, model, seed=3).compile(steps)
    b = ProgramCompiler(library, model, seed=3).compile(steps)
    c = ProgramCompiler(library, model, seed=4).compile(steps)
    for x, y in zip(a.steps, b.steps, strict=True):
        np.testing.assert_array_equal(
            x.compiled.trajectory.positions, y.compiled.trajectory.positions
        )
    assert not np.array_equal(
        a.steps[0].compiled.trajectory.positions, c.steps[0].compiled.trajectory.positions
    )


def test_unscrew_takes_the_grasp_twin_that_leaves_room_for_the_turn(
    library: SkillLibrary, model: RobotModel, tmp_path: Path
) -> None:
    program = plan_instruction("unscrew the cap of the screw bottle", library)
    bottle = Cylinder("screw bottle", 0.454, 0.080, 0.03, 0.108)
    import tempfile
    from pathlib import Path

    steps, _ = ground_program(
        program, library, {"screw bottle": bottle}, OfflineAgent(), Path(tempfile.mkdtemp())
    )
    compiled = ProgramCompiler(library, model).compile(steps)
    # (The torso's move to the program's posture, if any, comes first.)
    assert [(s.step.skill, s.arm) for s in compiled.steps if not s.parking] == [
        ("Grasp", "left"),
        ("Rotate", "left"),
    ]


def near_far_contacts(geometry: ObjectGeometry) -> list[GroundedKeypoint]:
    """A side grasp's contacts: the wall points nearest and farthest from the robot."""
    x, y, _ = geometry.centroid
    r = geometry.dimensions["diameter"] / 2.0
    z = geometry.points[:, 2].min() + geometry.dimensions["height"] / 2.0
    u = np.array([x, y]) / np.hypot(x, y)
    return [
        GroundedKeypoint("grasp_left", [x - r * u[0], y - r * u[1], z], [-u[0], -u[1], 0.0]),
        GroundedKeypoint("grasp_right", [x + r * u[0], y + r * u[1], z], [u[0], u[1], 0.0]),
    ]


def test_the_other_arm_parks_when_it_is_in_the_way(
    library: SkillLibrary, model: RobotModel
) -> None:
    lego = cylinder("lego", 0.45, 0.08, 0.02, 0.04)
    cup = cylinder("juice carton", 0.40, 0.02, 0.035, 0.09)  # taken from the side
    side = grounded(library, side_grasp_request(library, cup.name), near_far_contacts(cup), cup,
                    index=2)
    steps = [grasp_step(library, lego, 0), lift_step(library, lego, 1), side]
    program = ProgramCompiler(library, model).compile(steps)
    # The left arm lifts the lego over the cup; the right arm, reaching across the body for
    # the side grasp, would touch it there, so the left arm parks first, lego and all.
    assert [(s.step.index, s.arm, s.parking) for s in program.steps] == [
        (0, "left", False),
        (1, "left", False),
        (2, "left", True),
        (2, "right", False),
    ]
    park = program.steps[2]
    assert park.plan.skill == "Park"
    np.testing.assert_allclose(park.compiled.trajectory.positions[-1], model.park_position("left"))
    left = list(model.group_indices("left_arm"))
    np.testing.assert_allclose(program.final[left], model.park_position("left"))
    grasp = next(w for w in program.steps[3].plan.waypoints if w.stage == "grasp").pose
    approach = grasp.rotation[:, 0]
    assert abs(approach[2]) < 1e-9 and approach[1] > 0.9  # level, from the right arm's side


def test_later_steps_see_the_scene_as_the_program_left_it(
    library: SkillLibrary, model: RobotModel
) -> None:
    lego = cylinder("lego", 0.42, 0.22, 0.02, 0.04)
    box = cylinder("box", 0.40, 0.02, 0.06, 0.06)
    cup = cylinder("cup", 0.42, -0.22, 0.03, 0.06)
    mug = cylinder("mug", 0.50, 0.30, 0.03, 0.06)
    steps = pick_and_place(library, lego, box)  # the lego goes into the box
    steps += [grasp_step(library, cup, 4), lift_step(library, cup, 5), grasp_step(library, mug, 6)]
    # Grounded once, before anything moved: every step sees every other object where it was.
    steps = [
        replace(
            s,
            obstacles=tuple(
                o
                for o in (lego, box, cup, mug)
                if o.name not in {g.name for g in (s.held, s.target) if g}
            ),
        )
        for s in steps
    ]
    program = ProgramCompiler(library, model).compile(steps)
    seen = {s.step.index: s.step for s in program.steps if not s.parking}
    # The lego was let go in the box: no obstacle of its own from then on.
    assert "lego" not in {o.name for o in seen[4].obstacles}
    # The cup is in the right hand when the left arm grasps the mug: it is an obstacle
    # where the right tool has it, lifted off the table, not where it stood.
    carried = next(o for o in seen[6].obstacles if o.name == "cup")
    assert carried.points[:, 2].min() > cup.points[:, 2].min() + 0.03
    assert [s.arm for s in program.steps if not s.parking][4:] == ["right", "right", "left"]


def test_an_arm_that_pins_is_busy_for_the_steps_after_it(
    library: SkillLibrary, model: RobotModel
) -> None:
    pad = cylinder("pad", 0.42, 0.15, 0.05, 0.08)
    lego = cylinder("lego", 0.42, 0.0, 0.02, 0.04)
    centre = GroundedKeypoint("press_point", [*pad.centroid[:2], pad.top], [0.0, 0.0, 1.0])

    def press(mode: str) -> GroundedStep:
        request = request_for_step(library, "Press", "pad", mode=mode)
        return grounded(library, request, [centre], None, pad, index=0)

    pinned = ProgramCompiler(library, model).compile([press("pin"), grasp_step(library, lego, 1)])
    tapped = ProgramCompiler(library, model).compile([press("tap"), grasp_step(library, lego, 1)])
    # Pinning, the pressing arm stays on the pad (never parked): the lego goes to the other.
    assert pinned.steps[0].arm != pinned.steps[-1].arm
    assert not any(step.parking for step in pinned.steps)
    assert [e.action for e in pinned.steps[0].compiled.trajectory.gripper_events] == ["close"]
    # Tapping, it backs off and is free again (the lego is nearest it).
    assert tapped.steps[0].arm == tapped.steps[-1].arm


def test_a_parked_torso_move_parks_each_arm_away_from_park_then_moves_the_torso(
    library: SkillLibrary, model: RobotModel
) -> None:
    compiler = ProgramCompiler(library, model)
    lego = cylinder("red lego", 0.40, 0.10, 0.016, 0.02)
    step = grasp_step(library, lego, 0)
    start = WorldState.at_start(model).with_posture(model, "home")
    q = start.q.copy()
    left = list(model.group_indices("left_arm"))
    q[left] = model.park_position("left") + 0.2  # the left hand away from park
    state = start.with_q(q)
    moves = compiler.parked_torso_move(step, state, "lean_1")
    # Home is not the park configuration: both arms park, then the torso moves.
    assert [(m.arm, m.parking, m.torso) for m in moves] == [
        ("left", True, False), ("right", True, False), ("left", True, True)]
    assert compiler.parked_torso_move(step, state.parked(model, "left").parked(
        model, "right"), "lean_1")[0].torso  # nothing to park: the torso move alone
    end = moves[-1].compiled.trajectory.positions[-1]
    torso = list(model.group_indices("torso"))
    names = moves[-1].compiled.trajectory.joint_names
    assert names == tuple(model.joint_names[i] for i in torso)
    np.testing.assert_allclose(end, model.spec.torso_postures["lean_1"], atol=1e-6)


def _left_hand_holding(model: RobotModel, name: str, radius: float, height: float,
                       below: float) -> tuple[WorldState, WorldState, ObjectGeometry]:
    """Home (torso held there), the same with the left hand holding an upright cylinder
    reaching `below` [m] under its tool, and that cylinder."""
    start = WorldState.at_start(model).with_posture(model, "home")
    tool = model.tcp_pose(start.q, "left")
    x, y, z = tool.position
    thing = cylinder(name, x, y, radius, height, table=z - below)
    return start, start.after_grasp(name, HeldObject("left", tool, thing)), thing


def test_a_torso_move_carries_what_a_hand_holds_and_checks_it_against_the_scene(
    library: SkillLibrary, model: RobotModel
) -> None:
    # A towel hangs 10 cm under the left tool; a post stands 3 cm in front of it. Leaning
    # forward, the torso swings the tool 19 mm toward the post: held, the towel goes with it
    # (into the post's margin); standing on the table, it is an obstacle and stays put.
    compiler = ProgramCompiler(library, model)
    start, held, towel = _left_hand_holding(model, "towel", 0.02, 0.12, 0.10)
    centre = towel.centroid
    post = cylinder("post", centre[0] + 0.07, centre[1], 0.02, 0.12, table=0.76)
    step = replace(lift_step(library, towel, 1), obstacles=(post,))
    with pytest.raises(StepFailed) as failed:
        compiler.torso_move(step, held, "lean_2")
    assert failed.value.cause == "moving the torso to lean_2: towel comes 1.0 mm from post"
    assert compiler.torso_move(step, start, "lean_2") is not None


def test_a_parked_torso_move_leaves_an_arm_that_holds_something_where_it_is(
    library: SkillLibrary, model: RobotModel
) -> None:
    compiler = ProgramCompiler(library, model)
    _, held, lego = _left_hand_holding(model, "red lego", 0.016, 0.04, 0.03)
    moves = compiler.parked_torso_move(lift_step(library, lego, 1), held, "lean_1")
    assert [(m.arm, m.parking, m.torso) for m in moves] == [
        ("right", True, False), ("left", True, True)]


def test_later_steps_see_the_fingers_where_the_gripper_actions_left_them(
    library: SkillLibrary, model: RobotModel
) -> None:
    # Closed on the 40 mm lego, the fingers stay 40 mm apart for the carry (they stop on
    # it), not open as before the grasp; the release opens them 20 mm wider.
    steps = lego_into_bowl(library)
    compiler = ProgramCompiler(library, model)

    def opening(q: np.ndarray) -> float:
        return WorldState(q).opening(model, "left")

    carried = compiler.compile(steps[:2])
    assert opening(carried.final) == pytest.approx(0.04, abs=1e-3)
    assert opening(compiler.compile(steps).final) == pytest.approx(0.06, abs=1e-3)
