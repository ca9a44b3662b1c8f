"""The generated MJCF's control: actuators, gains, limits, gravity compensation, armature;
the controller's and the loop's errors."""

import re
from pathlib import Path

import numpy as np
import pytest

from maniskill.robot import RobotFileError, RobotModel
from maniskill.sim import ControlLoop, JointController, MujocoRobot


def test_every_arm_and_torso_joint_has_a_position_and_a_velocity_servo(
        robot_model: RobotModel, mujoco_robot: MujocoRobot) -> None:
    model, spec = mujoco_robot.model, robot_model.spec
    for name, gains in spec.control.joints.items():
        fact, joint = spec.facts.joint(name), model.joint(name)
        position, velocity = model.actuator(f"{name}_pos"), model.actuator(f"{name}_vel")
        for actuator in (position, velocity):
            assert actuator.trnid[0] == joint.id
        assert position.gainprm[0] == gains.kp and position.biasprm[1] == -gains.kp
        assert position.biasprm[2] == 0.0  # damping comes from the velocity servo
        np.testing.assert_array_equal(position.ctrlrange, [fact.lower, fact.upper])
        assert velocity.gainprm[0] == gains.kv and velocity.biasprm[2] == -gains.kv
        np.testing.assert_array_equal(velocity.ctrlrange, [-fact.velocity, fact.velocity])
        np.testing.assert_array_equal(model.jnt_actfrcrange[joint.id], [-fact.effort, fact.effort])
        assert model.jnt_actgravcomp[joint.id] == 1
        dof = model.jnt_dofadr[joint.id]
        assert (model.dof_armature[dof], model.dof_damping[dof]) == (gains.armature, gains.damping)


def test_fingers_have_force_capped_position_servos(robot_model: RobotModel,
                                                  mujoco_robot: MujocoRobot) -> None:
    model, drive = mujoco_robot.model, robot_model.spec.control.fingers
    for gripper in robot_model.spec.grippers.values():
        for finger in gripper.fingers:
            actuator = model.actuator(f"{finger}_pos")
            assert actuator.gainprm[0] == drive.gains.kp and actuator.biasprm[2] == -drive.gains.kv
            np.testing.assert_array_equal(actuator.forcerange, [-drive.force, drive.force])
            assert model.actuator_forcelimited[actuator.id] == 1


def test_gravity_is_compensated_on_every_body_with_mass(mujoco_robot: MujocoRobot) -> None:
    model = mujoco_robot.model
    for i in range(1, model.nbody):
        if model.body(i).name != "base_link" and model.body_mass[i] > 0.0:
            assert model.body_gravcomp[i] == 1.0, model.body(i).name


def test_the_home_keyframe_commands_home(robot_model: RobotModel,
                                         mujoco_robot: MujocoRobot) -> None:
    model, data = mujoco_robot.model, mujoco_robot.data
    controller = JointController(mujoco_robot, robot_model.spec)
    for name in robot_model.spec.control.joints:
        assert controller.target(name) == robot_model.spec.home[name]
        assert data.ctrl[model.actuator(f"{name}_vel").id] == 0.0
    assert controller.gripper_opening("left") == pytest.approx(0.08)
    assert model.opt.timestep == robot_model.spec.control.timestep


def test_a_model_without_actuators_is_refused(robot_model: RobotModel, tmp_path: Path) -> None:
    bare = tmp_path / "bare.xml"
    text = robot_model.spec.mjcf_path.read_text()
    text = re.sub(r"  <actuator>.*</actuator>\n", "", text, flags=re.DOTALL)
    bare.write_text(re.sub(r' ctrl="[^"]*"', "", text))
    with pytest.raises(RobotFileError) as error:
        JointController(MujocoRobot.from_file(bare), robot_model.spec)
    assert str(error.value).endswith("r1lite.xml: has no actuator 'torso_joint1_pos'; regenerate "
                                     "it with `python -m maniskill.robot.description_builder`")


def test_the_loop_refuses_another_timestep(robot_model: RobotModel,
                                           mujoco_robot: MujocoRobot) -> None:
    mujoco_robot.model.opt.timestep = 0.001
    with pytest.raises(RobotFileError) as error:
        ControlLoop(JointController(mujoco_robot, robot_model.spec))
    assert str(error.value).endswith("r1lite.xml: field 'option.timestep': 0.001 s is not "
                                     "robot.yaml's control.timestep 0.002 s")


def test_the_loop_steps_whole_control_periods(robot_model: RobotModel,
                                              mujoco_robot: MujocoRobot) -> None:
    loop = ControlLoop(JointController(mujoco_robot, robot_model.spec))
    assert loop.run(0.01) == 3  # 0.01 s at 4 ms: rounded up
    assert loop.time == pytest.approx(0.012)
