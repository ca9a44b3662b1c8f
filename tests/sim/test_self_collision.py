"""robot.yaml's self-collision pairs, checked by Pinocchio (coal) on the URDF's shapes, agree
with MuJoCo's distances between the MJCF's geoms."""

from collections import defaultdict

import mujoco
import numpy as np

from maniskill.robot import RobotModel
from maniskill.sim import MujocoRobot


def test_home_is_free_of_self_collision(robot_model: RobotModel) -> None:
    assert robot_model.self_collisions(None) == ()


def test_arms_folded_into_the_torso_collide(robot_model: RobotModel) -> None:
    q = robot_model.configuration({"left_arm_joint1": 1.6, "left_arm_joint2": 0.4,
                                   "left_arm_joint3": -0.3})
    assert ("left_arm_link3", "torso_link3") in robot_model.self_collisions(q)


def test_pinocchio_and_mujoco_agree_on_contacts(robot_model: RobotModel,
                                                mujoco_robot: MujocoRobot) -> None:
    model, data = mujoco_robot.model, mujoco_robot.data
    geoms: dict[str, list[int]] = defaultdict(list)
    for i in range(model.ngeom):
        geoms[model.body(model.geom_bodyid[i]).name].append(i)
    rng = np.random.default_rng(3)
    compared = colliding = 0
    for _ in range(40):
        q = rng.uniform(robot_model.lower, robot_model.upper)
        mujoco_robot.set_joint_positions(dict(zip(robot_model.joint_names, q, strict=True)))
        found = set(robot_model.self_collisions(q))
        for a, b in robot_model.spec.collision_pairs:
            distance = min(mujoco.mj_geomDistance(model, data, i, j, 0.05, None)
                           for i in geoms[a] for j in geoms[b])
            if abs(distance) < 1e-3:
                continue  # grazing: either answer is right
            compared += 1
            colliding += distance < 0
            assert (distance < 0) == ((a, b) in found), (a, b, distance, q.tolist())
    assert compared > 4000 and colliding > 20
