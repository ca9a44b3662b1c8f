"""The Pinocchio model: names, limits, configurations and FK of every kind of frame."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from maniskill.robot import (
    ConfigurationError,
    RobotFileError,
    RobotModel,
    UnknownFrameError,
    UnknownJointError,
    load_robot_model,
)


def test_joints_and_groups(robot_model: RobotModel) -> None:
    assert len(robot_model.joint_names) == 19
    assert robot_model.joint_names[:3] == robot_model.group("torso")
    assert [robot_model.joint_names[i] for i in robot_model.group_indices("right_arm")] == [
        f"right_arm_joint{i}" for i in range(1, 7)
    ]


def test_frames_cover_links_tcps_and_cameras(robot_model: RobotModel) -> None:
    frames = set(robot_model.frame_names)
    assert set(robot_model.spec.facts.links) <= frames
    assert {
        "left_tcp",
        "right_tcp",
        "left_fingertips",
        "right_fingertips",
        "camera_head_left_optical_frame",
        "left_D405_optical_frame",
    } <= frames
    assert len(frames) == len(robot_model.spec.facts.links) + 4 + 4


def test_hard_limits_come_from_the_urdf_and_the_facts(robot_model: RobotModel) -> None:
    root = ET.parse(robot_model.urdf_path).getroot()
    for joint in root.iter("joint"):
        limit = joint.find("limit")
        if limit is None:
            continue
        hard = robot_model.hard_limits[joint.attrib["name"]]
        fact = robot_model.spec.facts.joint(joint.attrib["name"])
        urdf = tuple(float(limit.attrib[k]) for k in ("lower", "upper", "velocity", "effort"))
        assert urdf == (hard.lower, hard.upper, hard.velocity, hard.effort)
        assert urdf == (fact.lower, fact.upper, fact.velocity, fact.effort)
    pin_model = robot_model._pin_model
    np.testing.assert_array_equal(pin_model.lowerPositionLimit, robot_model.lower)
    np.testing.assert_array_equal(pin_model.upperPositionLimit, robot_model.upper)


def test_operating_limits(robot_model: RobotModel) -> None:
    assert robot_model.operating_velocity("left_arm_joint4") == 1.5
    assert robot_model.operating_acceleration("torso_joint2") == 1.0
    assert robot_model.operating_position_limits("left_arm_joint2") == pytest.approx(
        (0.0174532925 + 0.02, 3.1241467075 - 0.02)
    )
    assert robot_model.operating_position_limits("left_gripper_finger_joint1") == (0.0, 0.05)


def test_configuration_from_mapping_keeps_home_elsewhere(robot_model: RobotModel) -> None:
    q = robot_model.configuration({"left_arm_joint1": 0.25})
    assert q[robot_model.index("left_arm_joint1")] == 0.25
    assert np.count_nonzero(q != robot_model.home) == 1
    assert robot_model.within_limits(q)
    assert not robot_model.within_limits({"torso_joint1": 1.0})


def test_configuration_errors(robot_model: RobotModel) -> None:
    with pytest.raises(ConfigurationError) as error:
        robot_model.configuration(np.zeros(7))
    assert str(error.value).startswith(
        "a configuration has 19 values, got 7; the model's 19 "
        "joints, in order: torso_joint1, torso_joint2,"
    )
    with pytest.raises(ConfigurationError, match=r"^not finite: left_arm_joint3;"):
        robot_model.configuration({"left_arm_joint3": float("nan")})
    with pytest.raises(UnknownJointError) as unknown:
        robot_model.configuration({"left_arm_joint7": 0.0})
    assert str(unknown.value).startswith("unknown joint 'left_arm_joint7'; known: left_arm_joint1")


def test_unknown_frame_lists_the_known(robot_model: RobotModel) -> None:
    with pytest.raises(UnknownFrameError) as error:
        robot_model.frame_pose(None, "left_tool")
    assert str(error.value).startswith("unknown frame 'left_tool'; known: base_link, ")
    assert "left_tcp" in error.value.known


def test_fk_of_a_fixed_chain_by_hand(robot_model: RobotModel) -> None:
    q = np.zeros(len(robot_model.joint_names))
    # All joints at 0: the torso stands straight, so torso_link3 is the sum of the offsets.
    pose = robot_model.frame_pose(q, "torso_link3")
    np.testing.assert_allclose(
        pose.position, [0.091831 + 9.6485e-05, 0.00036033 - 0.00185, 0.14865 + 0.7], atol=1e-12
    )
    np.testing.assert_allclose(pose.rotation, np.eye(3), atol=1e-12)
    assert pose.frame == "torso_link3" and pose.reference == "base_link"
    # Pitching torso_joint1 (axis +y) by a quarter turn lays the column forward along +x.
    q[robot_model.index("torso_joint1")] = np.pi / 2
    tilted = robot_model.frame_pose(q, "torso_link2").position
    np.testing.assert_allclose(tilted, [0.091831 + 0.35, 0.00036033 - 0.00185, 0.14865], atol=1e-12)


def test_tcp_is_between_the_fingertips(robot_model: RobotModel) -> None:
    poses = robot_model.frame_poses(None)
    for side in ("left", "right"):
        tcp = robot_model.tcp_pose(None, side)
        middle = (
            poses[f"{side}_gripper_finger_link1"].position
            + poses[f"{side}_gripper_finger_link2"].position
        ) / 2.0
        pad = robot_model.spec.geometry.finger_pad
        approach = tcp.rotation[:, 0]
        np.testing.assert_allclose(tcp.position, middle + pad.middle * approach, atol=1e-6)


def test_the_fingertips_frame_is_where_the_pads_end(robot_model: RobotModel) -> None:
    pad = robot_model.spec.geometry.finger_pad
    for side in ("left", "right"):
        tcp = robot_model.tcp_pose(None, side)
        tips = robot_model.frame_pose(None, f"{side}_fingertips")
        np.testing.assert_allclose(tips.position,
                                   tcp.position + (pad.end - pad.middle) * tcp.rotation[:, 0],
                                   atol=1e-9)
        np.testing.assert_allclose(tips.rotation, tcp.rotation, atol=1e-12)


def test_camera_pose_is_the_optical_frame(robot_model: RobotModel) -> None:
    pose = robot_model.camera_pose(None, "wrist_left")
    assert pose.frame == "left_D405_optical_frame"
    mount = robot_model.frame_pose(None, "left_D405_link")
    assert pose.distance_to(mount) == pytest.approx((0.0, 0.0), abs=1e-12)


def test_a_stale_urdf_is_reported(robot_copy: Path) -> None:
    urdf = robot_copy / "r1lite.urdf"
    urdf.write_text(urdf.read_text().replace('"left_tcp"', '"left_tool"'))
    with pytest.raises(RobotFileError) as error:
        load_robot_model(robot_copy)
    assert error.value.path == urdf
    assert error.value.problem == (
        "does not match facts.yaml and robot.yaml (missing: left_tcp);"
        " regenerate it with "
        "`python -m maniskill.robot.description_builder`"
    )


def test_a_missing_urdf_is_reported(robot_copy: Path) -> None:
    (robot_copy / "r1lite.urdf").unlink()
    with pytest.raises(RobotFileError, match=r"r1lite\.urdf: missing; generate it"):
        load_robot_model(robot_copy)


def test_frame_jacobian_matches_finite_differences(robot_model: RobotModel) -> None:
    rng = np.random.default_rng(5)
    q = robot_model.lower + (robot_model.upper - robot_model.lower) * rng.uniform(0.1, 0.9, 19)
    jacobian = robot_model.frame_jacobian(q, "left_tcp")
    assert jacobian.shape == (6, len(robot_model.joint_names))
    step = 1e-6
    base = robot_model.frame_pose(q, "left_tcp")
    for i in range(len(robot_model.joint_names)):
        moved = q.copy()
        moved[i] += step
        pose = robot_model.frame_pose(moved, "left_tcp")
        np.testing.assert_allclose(
            (pose.position - base.position) / step, jacobian[:3, i], atol=1e-5
        )
        skew = (pose.rotation @ base.rotation.T - np.eye(3)) / step
        np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], jacobian[3:, i], atol=1e-5)
    assert not jacobian[:, robot_model.group_indices("right_arm")].any()
    with pytest.raises(UnknownFrameError):
        robot_model.frame_jacobian(q, "nose")


def test_self_collisions_of_one_moving_arm_are_the_pairs_with_its_links(
    robot_model: RobotModel,
) -> None:
    # Both arms folded into the torso (found by sampling; every pair listed was seen).
    q = robot_model.configuration()
    q[list(robot_model.group_indices("left_arm"))] = [-0.488, 3.061, -0.126, -0.561, -1.191, 1.922]
    q[list(robot_model.group_indices("right_arm"))] = [2.523, 2.034, -0.134, -0.07, 0.074, -2.438]
    everything = robot_model.self_collisions(q)
    assert ("right_gripper_link", "torso_link3") in everything
    assert ("left_gripper_link", "torso_link3") in everything
    for arm in ("left", "right"):
        mine = tuple(
            p for p in everything if p[0].startswith(f"{arm}_") or p[1].startswith(f"{arm}_")
        )
        assert robot_model.self_collisions(q, arm) == mine
    with pytest.raises(ValueError, match="unknown arm 'middle'; known: left, right"):
        robot_model.self_collisions(q, "middle")


def test_a_links_boxes_are_where_its_frame_has_them(robot_model: RobotModel) -> None:
    q = robot_model.home
    (palm,) = [b for b in robot_model.link_boxes(q, ["left_gripper_link"])]
    # robot.yaml's gripper box: centre 5 mm behind the gripper link, half (35, 70, 22) mm.
    link = robot_model.frame_pose(q, "left_gripper_link")
    np.testing.assert_allclose(palm.centre, link.apply(np.array([-0.005, 0.0, 0.0])), atol=1e-9)
    np.testing.assert_allclose(palm.half_extents, [0.035, 0.07, 0.022], atol=1e-9)
    np.testing.assert_allclose(palm.rotation, link.rotation, atol=1e-9)
    assert robot_model.link_boxes(q, ["left_arm_link3"]) == ()  # a capsule: no box
    with pytest.raises(UnknownFrameError):
        robot_model.link_boxes(q, ["left_palm"])
