"""URDF, MJCF and facts agree on joint limits and masses; MJCF contact settings."""

import mujoco
import numpy as np
import pytest

from maniskill.robot import RobotModel
from maniskill.sim import MujocoRobot


def test_joint_limits_match_between_urdf_mjcf_and_facts(
        robot_model: RobotModel, mujoco_robot: MujocoRobot) -> None:
    facts = robot_model.spec.facts
    assert mujoco_robot.joint_names == robot_model.joint_names
    model = mujoco_robot.model
    for name in robot_model.joint_names:
        fact, hard = facts.joint(name), robot_model.hard_limits[name]
        assert (hard.lower, hard.upper) == (fact.lower, fact.upper)
        assert mujoco_robot.joint_range(name) == (fact.lower, fact.upper)
        joint = model.joint(name)
        assert model.jnt_limited[joint.id] == 1
        np.testing.assert_array_equal(model.jnt_actfrcrange[joint.id], [-fact.effort, fact.effort])
        assert (hard.velocity, hard.effort) == (fact.velocity, fact.effort)
        np.testing.assert_allclose(model.jnt_axis[joint.id], fact.axis)
        expected_type = (mujoco.mjtJoint.mjJNT_SLIDE if fact.type == "prismatic"
                         else mujoco.mjtJoint.mjJNT_HINGE)
        assert model.jnt_type[joint.id] == expected_type
    pin_model = robot_model._pin_model
    np.testing.assert_array_equal(pin_model.velocityLimit,
                                  [robot_model.hard_limits[n].velocity
                                   for n in robot_model.joint_names])
    np.testing.assert_array_equal(pin_model.effortLimit,
                                  [robot_model.hard_limits[n].effort
                                   for n in robot_model.joint_names])


def test_masses_match_the_facts(robot_model: RobotModel, mujoco_robot: MujocoRobot) -> None:
    model = mujoco_robot.model
    for link, mass in robot_model.spec.facts.masses.items():
        assert model.body(link).mass[0] == pytest.approx(mass, rel=1e-9)
    total = sum(robot_model.spec.facts.masses.values())
    assert model.body("base_link").subtreemass[0] == pytest.approx(total, rel=1e-9)
    pin_model = robot_model._pin_model
    # Pinocchio merges fixed links into their parent joint's body (the base into the universe).
    assert sum(inertia.mass for inertia in pin_model.inertias) == pytest.approx(total, rel=1e-9)
    assert pin_model.inertias[0].mass == pytest.approx(robot_model.spec.facts.masses["base_link"])


def test_finger_pads_and_contact_options(mujoco_robot: MujocoRobot) -> None:
    model = mujoco_robot.model
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert model.opt.impratio >= 10
    pads = [model.geom(i) for i in range(model.ngeom) if model.geom(i).name.endswith("_pad")]
    assert len(pads) == 4
    for pad in pads:
        assert pad.type[0] == mujoco.mjtGeom.mjGEOM_BOX
        assert pad.condim[0] >= 4
        assert pad.friction[0] <= 1.5


def test_the_fingers_close_onto_each_other(robot_model: RobotModel,
                                           mujoco_robot: MujocoRobot) -> None:
    """With both finger joints at 0 the pads' inner faces meet; the gap is the opening."""
    model, data = mujoco_robot.model, mujoco_robot.data
    for side in ("left", "right"):
        gripper = robot_model.spec.gripper(side)
        for opening in (0.0, 0.03, 0.1):
            first, second = gripper.finger_positions(opening)
            mujoco_robot.set_joint_positions(dict(zip(gripper.fingers, (first, second),
                                                      strict=True)))
            frame = mujoco_robot.frame_pose(gripper.link)
            faces = []
            for finger in (1, 2):
                geom = model.geom(f"{side}_gripper_finger_link{finger}_pad")
                centre = frame.inverse().apply(data.geom_xpos[geom.id])
                faces.append(centre[1] - np.sign(centre[1] if centre[1] else 1.5 - finger)
                             * geom.size[1])
            assert faces[0] - faces[1] == pytest.approx(opening, abs=1e-9)


def test_no_self_contact_at_home(mujoco_robot: MujocoRobot) -> None:
    mujoco.mj_forward(mujoco_robot.model, mujoco_robot.data)
    assert mujoco_robot.data.ncon == 0
