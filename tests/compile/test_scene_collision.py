"""Collision with the scene: obstacles, the table, the held object, intended contacts and
clearance waypoints, on the real R1-Lite model."""

from dataclasses import replace

import numpy as np
import pytest

from maniskill.compile.clearance_waypoints import with_clearance
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.finger_clearance import FingerClearance
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.joint_path import JointPath, JointSegment, plan_joint_path
from maniskill.compile.scene_check_records import (
    IntendedContacts,
    SceneCheckOptions,
    intended_contacts,
)
from maniskill.compile.scene_collision import check_scene_collisions, find_scene_collision
from maniskill.compile.scene_obstacles import contents_of, object_box, scene_obstacles
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.timing import time_joint_path
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.fill.filler import request_for_step
from maniskill.library import SkillLibrary
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from maniskill.robot.scene_geometry import CarriedBox, ObstacleBox
from maniskill.sim.scene_layout import HAND_CLEARANCE
from tests.compile.grounding_helpers import cylinder, grounded


def waypoint(model: RobotModel, stage: str, xyz: list[float], motion: str) -> Waypoint:
    rotation = model.tcp_pose(model.home, "left").rotation  # tool x pointing down
    return Waypoint(
        stage, Pose("left_tcp", "base_link", np.array(xyz), rotation), 0.005, 5.0, motion
    )


def post() -> ObjectGeometry:
    return cylinder("post", 0.36, 0.16, 0.03, 0.14)  # top at 0.89 m


def low_moves(model: RobotModel) -> CartesianPlan:
    """Two free moves 7 cm above the table, the post between their goals."""
    return CartesianPlan(
        0,
        "MoveTo",
        "left",
        (
            waypoint(model, "a", [0.36, 0.30, 0.82], "free"),
            waypoint(model, "b", [0.36, 0.02, 0.82], "free"),
        ),
    )


def bare_step(obstacles: tuple[ObjectGeometry, ...]) -> GroundedStep:
    return GroundedStep(
        0, "MoveTo", None, {}, "sha256:" + "0" * 64, (), None, None, obstacles=obstacles
    )


def test_the_obstacle_between_start_and_goal_is_found(model: RobotModel) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    step = bare_step((post(),))
    report = find_scene_collision(model, path, step, plan)
    assert report.collision is not None
    assert report.collision.obstacle == "post"
    assert report.collision.link.startswith("left_")
    assert report.collision.stage in ("a", "b")
    assert report.collision.distance < SceneCheckOptions().margin
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(model, path, step, plan)
    error = caught.value
    assert (error.obstacle, error.link, error.exit_code) == ("post", report.collision.link, 2)
    assert error.sample == report.collision.sample
    assert str(error).startswith(f"collision risk in step 0: {error.link} is ")
    assert "from post (margin 5.0 mm) at path sample" in str(error)
    # When the timed trajectory would get there: inside it, and said in the message.
    duration = time_joint_path(model, path).duration
    assert error.time_s is not None and 0.0 < error.time_s < duration
    assert f"at path sample {error.sample} (t = {error.time_s:.3f} s), stage " in str(error)
    # Without the post the same path is clear.
    assert find_scene_collision(model, path, bare_step(()), plan).collision is None


def test_a_pose_below_the_table_top_is_a_collision_risk(model: RobotModel) -> None:
    plan = CartesianPlan(
        0, "MoveTo", "left", (waypoint(model, "down", [0.45, 0.20, 0.74], "linear"),)
    )
    path = plan_joint_path(model, plan, model.home)
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(model, path, bare_step(()), plan)
    assert caught.value.obstacle == "table"
    assert caught.value.stage == "down"
    table = scene_obstacles(bare_step(()))[0]
    assert table.name == "table" and table.top == pytest.approx(0.75)


def test_margins_are_respected(model: RobotModel) -> None:
    links = [n for n in model.spec.facts.links if n.startswith("left_")]
    tcp = model.tcp_pose(model.home, "left").position
    slab = ObstacleBox("slab", tcp - [0.0, 0.0, 0.5], [0.1, 0.1, 0.1])  # top 0.4 m below
    scene = model.scene_geometry(links, [slab])
    distance = model.scene_contacts(model.home, scene, 1.0)[0].distance
    assert 0.2 < distance < 0.4
    assert model.scene_contacts(model.home, scene, distance - 0.002) == ()
    near = model.scene_contacts(model.home, scene, distance + 0.002)
    assert near and {c.obstacle for c in near} == {"slab"}
    assert near[0].distance == pytest.approx(distance)
    # The compile-level margin: a block 2 cm under the gripper is fine at 1 cm, not at 3 cm.
    top = slab.top + distance - 0.02
    x, y = float(tcp[0]), float(tcp[1])
    corners = np.array([[x + dx, y + dy, z] for dx in (-0.1, 0.1) for dy in (-0.1, 0.1)
                        for z in (top - 0.02, top)])
    block = ObjectGeometry("block", corners, {"height": 0.02})
    step = bare_step((block,))
    plan = CartesianPlan(0, "MoveTo", "left", (waypoint(model, "up", [*tcp[:2], 0.905], "linear"),))
    path = plan_joint_path(model, plan, model.home)
    tight = SceneCheckOptions(margin=0.01, inflation=0.0)
    wide = SceneCheckOptions(margin=0.03, inflation=0.0)
    assert find_scene_collision(model, path, step, plan, tight).collision is None
    found = find_scene_collision(model, path, step, plan, wide).collision
    assert found is not None and found.obstacle == "block" and found.sample == 0
    assert found.distance == pytest.approx(0.02, abs=1e-6)


def test_fingers_on_the_grasped_object_are_allowed_and_named(
    model: RobotModel, library: SkillLibrary
) -> None:
    cup = cylinder("black cup", 0.45, 0.15, 0.045, 0.09)
    rim = [
        GroundedKeypoint("grasp_left", [0.45, 0.195, 0.84]),
        GroundedKeypoint("grasp_right", [0.45, 0.105, 0.84]),
    ]
    request = request_for_step(library, "Grasp", "black cup", meta="Pour", ablation="a2")
    step = grounded(library, request, rim, cup)
    plan = TemplateInstantiator(library).instantiate(
        step, "left", model.tcp_pose(model.home, "left"), np.random.default_rng(0)
    )
    path = plan_joint_path(model, plan, model.home)
    report = check_scene_collisions(
        model, path, step, plan, intended=intended_contacts(library, step)
    )
    grasp = [a for a in report.allowed if a.reason == "grasp"]
    assert grasp and all(a.obstacle == "black cup" for a in grasp)
    assert {a.link for a in grasp} <= {
        "left_gripper_link",
        "left_gripper_finger_link1",
        "left_gripper_finger_link2",
    }
    # With the cup as a plain obstacle (another step's), the same fingers collide.
    other = replace(step, held=None, obstacles=(cup,))
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(model, path, other, plan)
    assert caught.value.obstacle == "black cup"


def test_the_held_object_may_settle_on_its_target_at_place(
    model: RobotModel, library: SkillLibrary
) -> None:
    lego = cylinder("red lego", 0.45, 0.20, 0.02, 0.06, table=0.85)  # in hand, 5 cm below
    box = cylinder("brown box", 0.42, 0.05, 0.06, 0.08)  # top at 0.83 m
    request = request_for_step(library, "MoveTo", "red lego", meta="Place", target="brown box")
    step = grounded(
        library, request, [GroundedKeypoint("target_point", [0.42, 0.05, 0.83])], lego, box
    )
    intended = intended_contacts(library, step)
    assert intended.place_stages == frozenset({"settle"})
    plan = CartesianPlan(
        0,
        "MoveTo",
        "left",
        (
            waypoint(model, "transit", [0.42, 0.05, 0.94], "free"),
            waypoint(model, "settle", [0.42, 0.05, 0.882], "linear"),  # the lego's foot on the box
        ),
    )
    path = plan_joint_path(model, plan, model.home)
    report = check_scene_collisions(model, path, step, plan, intended=intended)
    assert [(a.link, a.obstacle, a.reason) for a in report.allowed] == [
        ("red lego", "brown box", "place")
    ]
    # Not intended at transit: the same descent there is a collision of the held object.
    early = CartesianPlan(
        0, "MoveTo", "left", (waypoint(model, "transit", [0.42, 0.05, 0.882], "free"),)
    )
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(
            model,
            plan_joint_path(model, early, model.home),
            step,
            early,
            intended=IntendedContacts(frozenset({"settle"})),
        )
    assert (caught.value.link, caught.value.obstacle) == ("red lego", "brown box")


def test_intended_stages_come_from_the_dsl(library: SkillLibrary) -> None:
    button = cylinder("push button", 0.45, 0.0, 0.03, 0.04)
    press = request_for_step(library, "Press", "push button")
    step = grounded(library, press, [], None, button)
    assert intended_contacts(library, step) == IntendedContacts(
        frozenset(), frozenset({"pre_press", "press", "release_press"})
    )
    grasp = request_for_step(library, "Grasp", "push button")
    assert intended_contacts(library, grounded(library, grasp, [], button)) == IntendedContacts()


def test_clearance_is_only_inserted_before_a_free_waypoint(model: RobotModel) -> None:
    plan = CartesianPlan(
        0, "MoveTo", "left", (waypoint(model, "down", [0.45, 0.2, 0.8], "linear"),)
    )
    with pytest.raises(ValueError, match="waypoint 0 of step 0 is not a free waypoint"):
        with_clearance(plan, bare_step((post(),)), 0, model.tcp_pose(model.home, "left"))


#: The right arm's joints with its tool over the middle of the table (0.42, 0.0, 0.88 m).
RIGHT_OVER_THE_MIDDLE = [1.131, 2.121, -1.993, 1.029, -0.706, 0.977]


def left_swing(model: RobotModel, turn: float, stage: str) -> tuple[JointPath, np.ndarray]:
    """The left arm turning `turn` rad about its first joint toward the middle, in a straight
    joint line of 10 pieces (stage `stage`), the right arm over the middle; and its end."""
    start = model.configuration()
    start[list(model.group_indices("right_arm"))] = RIGHT_OVER_THE_MIDDLE
    left = list(model.group_indices("left_arm"))
    a = start[left].copy()
    b = a + np.array([turn, 0.0, 0.0, 0.0, 0.0, 0.0])
    points = np.array([a + (b - a) * t for t in np.linspace(0.0, 1.0, 11)])
    tools = []
    for point in points:
        q = start.copy()
        q[left] = point
        tools.append(model.tcp_pose(q, "left").position)
    segment = JointSegment(points, ("start", *(stage,) * 10), np.array(tools), None)
    end = start.copy()
    end[left] = b
    return JointPath(0, "MoveTo", "left", model.group("left_arm"), start, (segment,)), end


def test_a_free_move_through_the_other_arm_is_a_collision(model: RobotModel) -> None:
    # Both ends of the swing are collision-free; on the way the hands meet.
    path, end = left_swing(model, -0.4, "across")
    tool = model.tcp_pose(end, "left").position
    plan = CartesianPlan(0, "MoveTo", "left", (waypoint(model, "across", list(tool), "free"),))
    assert model.self_collisions(path.start) == () and model.self_collisions(end) == ()
    found = find_scene_collision(model, path, bare_step(()), plan).collision
    assert found is not None
    assert (found.link, found.obstacle, found.stage, found.waypoint, found.distance) == (
        "left_gripper_link",
        "right_gripper_link",
        "across",
        0,
        0.0,
    )
    # The same move with the right arm at home is clear.
    home = replace(path, start=model.configuration())
    assert find_scene_collision(model, home, bare_step(()), plan).collision is None


def _swing_holding_a_rod(model: RobotModel, name: str) -> tuple[JointPath, ObjectGeometry]:
    """The left arm's 0.15 rad swing toward the middle, holding 16 cm of points `name` that
    point from its tool toward the right tool."""
    path, _ = left_swing(model, -0.15, "carry")
    tool = model.tcp_pose(path.start, "left").position
    return path, ObjectGeometry(
        name,
        np.array([tool + np.array([0.0, -k, -0.02]) for k in np.linspace(0.0, 0.16, 9)]),
        {"height": 0.04, "length": 0.16, "width": 0.02, "depth": 0.02, "diameter": 0.02},
    )


def test_what_one_arm_carries_may_not_touch_the_other_arm(model: RobotModel) -> None:
    # The left arm holds a 16 cm rod pointing toward the middle, where the right tool is,
    # and turns 0.15 rad toward it: the rod meets the right fingers; the bare arm does not.
    path, rod = _swing_holding_a_rod(model, "rod")
    carrying = GroundedStep(0, "MoveTo", None, {}, "sha256:" + "0" * 64, (), rod, None)
    found = find_scene_collision(model, path, carrying).collision
    assert found is not None and (found.link, found.obstacle) == (
        "rod",
        "right_gripper_finger_link1",
    )
    assert find_scene_collision(model, path, bare_step(())).collision is None


def test_what_the_other_arm_pins_is_not_carried_as_a_box(
        model: RobotModel, library: SkillLibrary) -> None:
    # The same swing holding the same points, now a cloth's edge that the right arm pins:
    # only a flap moves, bending over what it meets, so the hand alone is checked.
    path, cloth = _swing_holding_a_rod(model, "towel")
    folding = GroundedStep(0, "MoveTo", "fold", {}, "sha256:" + "0" * 64, (), cloth, cloth)
    intended = intended_contacts(library, folding, {"right": "towel"})
    assert intended.held_pinned
    assert not intended_contacts(library, folding, {"right": "rod"}).held_pinned
    assert find_scene_collision(model, path, folding, intended=intended).collision is None
    assert find_scene_collision(model, path, folding).collision is not None


def test_a_fingertip_grasp_may_come_near_the_table_only_in_the_stages_it_names(
    model: RobotModel, library: SkillLibrary
) -> None:
    # A pen 12 mm high lying across x, its contacts on its sides at its equator.
    xs, ys, zs = np.meshgrid(np.linspace(0.38, 0.52, 15), [0.194, 0.206], [0.75, 0.762])
    pen = ObjectGeometry("black pen", np.stack([xs, ys, zs], axis=-1).reshape(-1, 3),
                         {"height": 0.012, "length": 0.14, "width": 0.012, "depth": 0.14,
                          "diameter": 0.14})
    sides = [GroundedKeypoint("grasp_left", [0.45, 0.206, 0.756]),
             GroundedKeypoint("grasp_right", [0.45, 0.194, 0.756])]
    request = request_for_step(library, "Grasp", "black pen", meta="Pick")
    step = grounded(library, request, sides, pen)
    fingers = FingerClearance(model.spec.geometry.finger_pad)
    plan = TemplateInstantiator(library, fingers=fingers).instantiate(
        step, "left", model.tcp_pose(model.home, "left"), np.random.default_rng(0)
    )
    assert plan.touch_stages == frozenset({"grasp", "post_grasp"})
    path = plan_joint_path(model, plan, model.home)
    report = check_scene_collisions(
        model, path, step, plan, intended=intended_contacts(library, step)
    )
    touch = [a for a in report.allowed if a.reason == "touch"]
    assert touch and {a.obstacle for a in touch} == {"table"}
    assert all(0.0 <= a.distance < 0.005 for a in touch)
    # The same plan without the fingertip grasp's stages: the fingers collide with the table.
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(model, path, step, replace(plan, touch_stages=frozenset()),
                               intended=intended_contacts(library, step))
    assert caught.value.obstacle == "table"


def test_a_turned_object_is_checked_as_its_own_box_not_the_square_around_it(
        model: RobotModel) -> None:
    tcp = model.tcp_pose(model.home, "left").position
    # A 30 x 4 cm bar at 45°, its middle 12 cm beside the tool: the tool stands inside the
    # 24 cm square around the bar, 10 cm from the bar itself.
    turn = np.array([np.cos(np.pi / 4), np.sin(np.pi / 4)])
    side = np.array([-turn[1], turn[0]])
    middle = tcp[:2] + 0.12 * side
    points = np.array([[*(middle + a * turn + b * side), z] for a in (-0.15, 0.15)
                       for b in (-0.02, 0.02) for z in (tcp[2] - 0.02, tcp[2] + 0.02)])
    bar = ObjectGeometry("bar", points, {"height": 0.04})
    (_, box) = scene_obstacles(bare_step((bar,)), SceneCheckOptions(inflation=0.005))
    assert box.half_extents == pytest.approx([0.155, 0.025, 0.025])
    assert box.centre == pytest.approx([*middle, tcp[2]])
    assert abs(float(box.rotation[:2, 0] @ turn)) == pytest.approx(1.0)
    links = [n for n in model.spec.facts.links if n.startswith("left_")]
    assert model.scene_contacts(model.home, model.scene_geometry(links, [box]), 0.01) == ()
    square = ObstacleBox.around("bar", points, 0.005)
    assert model.scene_contacts(model.home, model.scene_geometry(links, [square]), 0.01)


def test_the_layouts_hand_room_keeps_the_checks_clearance() -> None:
    options = SceneCheckOptions()
    assert pytest.approx(options.margin + options.inflation) == HAND_CLEARANCE


def test_a_round_object_is_checked_as_its_upright_cylinder_not_its_square(
        model: RobotModel) -> None:
    tcp = model.tcp_pose(model.home, "left").position
    # A 12 cm disc beside the tool point, 15 mm short of it diagonally, where its square's
    # corner (0.41 of the radius past the disc) reaches past the tool point.
    radius = 0.06
    centre = tcp[:2] - (radius + 0.015) * np.array([1.0, 1.0]) / np.sqrt(2.0)
    angles = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    points = np.array([[*(centre + r * np.array([np.cos(a), np.sin(a)])), z]
                       for r in (radius / 2, radius) for a in angles
                       for z in (tcp[2] - 0.01, tcp[2] + 0.01)])
    disc = ObjectGeometry("disc", points, {"height": 0.02})
    (_, cylinder_box) = scene_obstacles(bare_step((disc,)), SceneCheckOptions(inflation=0.0))
    assert cylinder_box.radius == pytest.approx(radius)
    assert cylinder_box.half_extents == pytest.approx([radius, radius, 0.01])
    # The tool point as a 2 mm cube carried by the tool, against each shape.
    probe = CarriedBox("probe", "left_tcp", np.zeros(3), np.full(3, 0.001))
    square = ObstacleBox.around("disc", points, 0.0)
    (to_cylinder,) = model.scene_contacts(
        model.home, model.scene_geometry([], [cylinder_box], [probe]), 0.1)
    (to_square,) = model.scene_contacts(model.home, model.scene_geometry([], [square], [probe]),
                                        0.1)
    assert to_cylinder.distance == pytest.approx(0.015 - 0.001, abs=5e-4)
    assert to_square.distance < 0.0


def test_each_grounded_object_is_fitted_once_per_inflation() -> None:
    post_geometry = post()
    first = object_box(post_geometry, 0.005)
    assert object_box(post_geometry, 0.005) is first
    grown = object_box(post_geometry, 0.010)
    assert grown is not first
    assert grown.half_extents == pytest.approx(first.half_extents + 0.005)


def test_a_round_object_carried_is_checked_as_its_cylinder_not_its_square(
        model: RobotModel) -> None:
    tool = model.tcp_pose(model.home, "left")
    # A cup 9 cm across held with its centre 4.5 cm along the tool's y, and a 2 mm cube
    # 10 mm off its wall diagonally, where the square's corner reaches past the cube.
    centre = tool.apply(np.array([0.0, 0.045, 0.0]))
    angles = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    points = np.array([[centre[0] + 0.045 * np.cos(a), centre[1] + 0.045 * np.sin(a), z]
                       for a in angles for z in (centre[2] - 0.04, centre[2] + 0.04)])
    cup = CarriedBox.upright_in("cup", "left_tcp", tool, points, 0.0)
    assert cup.radius == pytest.approx(0.045, abs=1e-3)
    corner = centre + (0.045 + 0.010) * np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    cube = ObstacleBox("cube", corner, np.full(3, 0.001))
    (contact,) = model.scene_contacts(model.home, model.scene_geometry([], [cube], [cup]), 0.1)
    assert contact.distance == pytest.approx(0.010 - 0.001, abs=1e-3)
    square = CarriedBox(cup.name, cup.frame, cup.centre, cup.half_extents, cup.rotation)
    (to_square,) = model.scene_contacts(model.home, model.scene_geometry([], [cube], [square]),
                                        0.1)
    assert to_square.distance < 0.0


def test_what_stands_in_the_carried_object_is_carried_with_it(model: RobotModel) -> None:
    # The left arm's swing holding a cup, a brick standing in it up between the fingers:
    # the brick moves with the cup, so neither the fingers nor the cup meet it.
    path, _ = left_swing(model, -0.15, "carry")
    tool = model.tcp_pose(path.start, "left").position
    cup = cylinder("black cup", float(tool[0]), float(tool[1]), 0.045, 0.09,
                   table=float(tool[2]) - 0.086)
    brick = cylinder("blue lego", float(tool[0]), float(tool[1]), 0.012, 0.03,
                     table=float(tool[2]) - 0.02)
    beside = cylinder("red lego", float(tool[0]) + 0.2, float(tool[1]), 0.012, 0.03,
                      table=float(tool[2]) - 0.06)
    assert contents_of(cup, (brick, beside)) == (brick,)
    carrying = GroundedStep(0, "MoveTo", None, {}, "sha256:" + "0" * 64, (), cup, None,
                            obstacles=(brick,))
    assert find_scene_collision(model, path, carrying).collision is None
    # Not in the cup (standing on the table under the tool), it is an obstacle.
    on_table = replace(carrying, held=replace(cup, points=cup.points + np.array([0.0, 0.3, 0.0])))
    found = find_scene_collision(model, path, on_table).collision
    assert found is not None and found.obstacle == "blue lego"
