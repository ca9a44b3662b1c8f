"""robot.yaml and facts.yaml: what they say, and bad input named by file and field."""

from pathlib import Path

import numpy as np
import pytest

from maniskill.exceptions import RobotModelError
from maniskill.robot import RobotFileError, RobotSpec, UnknownGroupError, load_robot_spec
from maniskill.robot.robot_model import load_robot_model


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def test_groups_cover_every_moving_joint(robot_spec: RobotSpec) -> None:
    assert list(robot_spec.groups) == ["torso", "left_arm", "right_arm", "left_gripper",
                                       "right_gripper"]
    assert [len(j) for j in robot_spec.groups.values()] == [3, 6, 6, 2, 2]
    grouped = [j for joints in robot_spec.groups.values() for j in joints]
    assert sorted(grouped) == sorted(j.name for j in robot_spec.facts.moving_joints)


def test_operating_limits_are_tabletop_rates(robot_spec: RobotSpec) -> None:
    limits = robot_spec.operating_limits
    assert limits.velocity("left_arm") == 1.5 and limits.acceleration("left_arm") == 4.0
    assert 0.0 < limits.speed_scale <= 1.0
    for group, joints in robot_spec.groups.items():
        for joint in joints:
            assert limits.velocity(group) < robot_spec.facts.joint(joint).velocity


def test_collision_pairs_name_links_and_skip_neighbours(robot_spec: RobotSpec) -> None:
    links = set(robot_spec.facts.links)
    neighbours = {frozenset((j.parent, j.child)) for j in robot_spec.facts.joints}
    assert len(robot_spec.collision_pairs) > 50
    for a, b in robot_spec.collision_pairs:
        assert a in links and b in links and a < b
        assert frozenset((a, b)) not in neighbours
    assert ("left_gripper_link", "right_gripper_link") in robot_spec.collision_pairs


def test_cameras(robot_spec: RobotSpec) -> None:
    head, wrist = robot_spec.camera("head_left"), robot_spec.camera("wrist_right")
    assert (head.kind, head.width, head.height) == ("rgb", 1280, 720)
    assert (wrist.kind, wrist.width, wrist.height) == ("rgbd", 640, 360)
    assert wrist.fovy_deg == 58.0 and abs(wrist.fovx_deg - 87.0) < 3.0  # the D405's 87x58
    assert wrist.mount == "right_D405_link" and wrist.depth_range == (0.07, 0.5)
    with pytest.raises(UnknownGroupError) as error:
        robot_spec.camera("head_centre")
    assert str(error.value) == ("unknown camera 'head_centre'; known: head_left, head_right, "
                                "wrist_left, wrist_right")


def test_missing_field_names_file_and_field(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "  speed_scale: 1.0\n", "")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert str(error.value) == (
        f"{robot_copy / 'robot.yaml'}: field 'operating_limits.speed_scale': missing "
        "(present here: position_margin, groups)")
    assert isinstance(error.value, RobotModelError) and error.value.exit_code == 1


def test_unknown_joint_in_group(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "torso: [torso_joint1,", "torso: [torso_joint0,")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "groups.torso[0]"
    assert "'torso_joint0' is not a moving joint of the facts; known: left_arm_joint1" in str(
        error.value)


def test_home_outside_limits(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "  torso_joint1: -0.400", "  torso_joint1: 0.9")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert str(error.value).endswith(
        "field 'home.torso_joint1': 0.9 is outside the joint's limits [-1.55335, 0.41888]")


def test_park_outside_limits_and_unknown_joints(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "  left_arm_joint2: 0.751", "  left_arm_joint2: -0.5")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert str(error.value).endswith(
        "field 'park.left_arm_joint2': -0.5 is outside the joint's limits [0.0174533, 3.12415]")
    _edit(robot_copy / "robot.yaml", "  left_arm_joint2: -0.5", "  torso_joint1: -0.5")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "park.torso_joint1"
    assert error.value.problem.startswith("unknown field; allowed here: left_arm_joint1,")


def test_park_reaches_its_documented_tool_points() -> None:
    model = load_robot_model()
    for side, y in (("left", 0.36), ("right", -0.36)):
        q = model.configuration()
        q[list(model.group_indices(f"{side}_arm"))] = model.park_position(side)
        np.testing.assert_allclose(model.tcp_pose(q, side).position, [0.30, y, 1.0], atol=2e-3)
        assert model.self_collisions(q) == ()


def test_wrong_type(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "    width: 1280\n", "    width: wide\n")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "cameras[0].width"
    assert error.value.problem == "expected a positive integer, got str 'wide'"


def test_operating_speed_above_motor_speed(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "torso: {velocity: 0.5,", "torso: {velocity: 3.0,")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "operating_limits.groups.torso.velocity"
    assert error.value.problem == "3 exceeds the motor limit 2.5 of 'torso_joint1'"


def test_gripper_range_must_match_finger_limits(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "opening: [0.0, 0.10]", "opening: [0.0, 0.12]")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "gripper_mapping.opening"
    assert "give openings 0 .. 0.1 m, not 0 .. 0.12" in error.value.problem


def test_pad_friction_is_capped(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "friction: 1.2}", "friction: 2.0}")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "geometry.finger_pad.friction"


def test_unknown_collision_link(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "b: [base_link,", "b: [base_lnk,")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "collision_pairs[1].b[0]"
    assert error.value.problem == "'base_lnk' is not a link of the facts"


def test_not_yaml(robot_copy: Path) -> None:
    (robot_copy / "robot.yaml").write_text("groups: [unclosed\n")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "" and error.value.problem.startswith("not valid YAML at line")


def test_missing_facts_file(robot_copy: Path) -> None:
    (robot_copy / "facts.yaml").unlink()
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.path == robot_copy / "facts.yaml"
    assert error.value.problem == "file does not exist"


def test_bad_fact_names_its_field(robot_copy: Path) -> None:
    _edit(robot_copy / "facts.yaml", "velocity: 2.5, effort: 100, child_mass: 4.807",
          "velocity: -2.5, effort: 100, child_mass: 4.807")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert str(error.value) == (f"{robot_copy / 'facts.yaml'}: field 'torso[0].velocity': "
                                "expected a positive number, got -2.5")


def test_frame_names_must_be_new(robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "{name: right_tcp,", "{name: left_tcp,")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "grippers.right.tcp.name"
    assert error.value.problem == "'left_tcp' is already a link, joint or frame name"


def test_fingertips_off_the_pads_end_are_refused_with_where_they_belong(
        robot_copy: Path) -> None:
    _edit(robot_copy / "robot.yaml", "{name: left_fingertips, xyz: [0.08689,",
          "{name: left_fingertips, xyz: [0.09,")
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert error.value.field == "grippers.left.fingertips"
    assert error.value.problem == (
        "the fingertips must lie where the pads end: xyz [0.08689, 0, 0] and the tcp's rpy "
        "[0, 0, 0] (geometry.finger_pad: start 0.01, end 0.05), not xyz [0.09, 0, 0]")


def test_a_key_twice_is_refused(robot_copy: Path) -> None:
    path = robot_copy / "robot.yaml"
    path.write_text(path.read_text() + "groups: {}\n")
    lines = path.read_text().count("\n")
    first = path.read_text().splitlines().index("groups:") + 1
    with pytest.raises(RobotFileError) as error:
        load_robot_spec(robot_copy)
    assert (error.value.path, error.value.field) == (path, "")
    assert error.value.problem == (
        f"not valid YAML at line {lines}, column 1: key 'groups' appears twice in a mapping "
        f"(first at line {first})"
    )
