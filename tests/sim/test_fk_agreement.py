"""Pinocchio (URDF) and MuJoCo (MJCF) forward kinematics agree at every frame."""

import numpy as np

from maniskill.robot import RobotModel
from maniskill.sim import MujocoRobot

POSITION_TOLERANCE = 1e-6  # [m]
ANGLE_TOLERANCE = 1e-4  # [rad]


def _random_configurations(model: RobotModel, count: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(model.lower, model.upper, size=(count, len(model.joint_names)))


def test_every_frame_agrees_at_100_random_configurations(
        robot_model: RobotModel, mujoco_robot: MujocoRobot) -> None:
    links = robot_model.spec.facts.links
    sites = [f.name for f in robot_model.spec.contact_frames] + [
        c.optical_frame for c in robot_model.spec.cameras]
    assert set(mujoco_robot.body_names) == set(links)
    assert set(mujoco_robot.site_names) == set(sites)
    assert set(mujoco_robot.camera_names) == {c.name for c in robot_model.spec.cameras}
    worst = (0.0, 0.0)
    for q in _random_configurations(robot_model, 100, seed=20240611):
        mujoco_robot.set_joint_positions(dict(zip(robot_model.joint_names, q, strict=True)))
        expected = robot_model.frame_poses(q)
        pairs = [(expected[name], mujoco_robot.frame_pose(name, "base_link"))
                 for name in (*links, *sites)]
        pairs += [(expected[c.optical_frame], mujoco_robot.camera_pose(c.name, "base_link"))
                  for c in robot_model.spec.cameras]
        for pinocchio_pose, mujoco_pose in pairs:
            distance, angle = pinocchio_pose.distance_to(mujoco_pose)
            assert distance < POSITION_TOLERANCE, (pinocchio_pose, mujoco_pose)
            assert angle < ANGLE_TOLERANCE, (pinocchio_pose, mujoco_pose)
            worst = (max(worst[0], distance), max(worst[1], angle))
    assert worst[0] < POSITION_TOLERANCE and worst[1] < ANGLE_TOLERANCE


def test_the_home_keyframe_is_robot_yaml_home(robot_model: RobotModel,
                                              mujoco_robot: MujocoRobot) -> None:
    for name, value in zip(robot_model.joint_names, robot_model.home, strict=True):
        assert mujoco_robot.joint_position(name) == value
    for side in ("left", "right"):
        tcp = robot_model.spec.gripper(side).tcp.name
        distance, angle = robot_model.tcp_pose(None, side).distance_to(
            mujoco_robot.frame_pose(tcp, "base_link"))
        assert distance < 1e-9 and angle < 1e-9
