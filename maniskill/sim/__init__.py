"""MuJoCo worlds for the robot (the only place, with backends/mujoco, that imports mujoco)."""

from maniskill.sim.mujoco_model import MujocoRobot

__all__ = ["MujocoRobot"]
