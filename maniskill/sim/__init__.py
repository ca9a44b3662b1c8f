"""MuJoCo worlds for the robot (the only place, with backends/mujoco, that imports mujoco)."""

from maniskill.sim.control_loop import ControlLoop
from maniskill.sim.joint_controller import JointController
from maniskill.sim.mujoco_model import MujocoRobot

__all__ = ["ControlLoop", "JointController", "MujocoRobot"]
