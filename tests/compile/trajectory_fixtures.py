"""Test aids for the trajectory stages: the robot, and a pick-and-place plan near home."""

from functools import cache

import numpy as np

from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model


def offset_pose(model: RobotModel, arm: str, dx: float, dy: float, dz: float) -> Pose:
    """The home tool pose of `arm` moved by (dx, dy, dz) [m], same orientation."""
    home = model.tcp_pose(model.home, arm)
    return Pose(home.frame, home.reference, home.position + np.array([dx, dy, dz]), home.rotation)


def pick_place_plan(model: RobotModel, arm: str = "left", step: int = 3) -> CartesianPlan:
    """Free to a pre-grasp, a linear 7 cm approach that closes the gripper, a linear lift,
    a free move that opens it."""
    s = 1.0 if arm == "left" else -1.0
    return CartesianPlan(
        step,
        "Pick",
        arm,
        (
            Waypoint(
                "pregrasp", offset_pose(model, arm, 0.05, 0.05 * s, -0.05), 0.005, 5.0, "free"
            ),
            Waypoint(
                "approach",
                offset_pose(model, arm, 0.05, 0.05 * s, -0.12),
                0.003,
                3.0,
                "linear",
                "close",
                0.03,
                0.3,
            ),
            Waypoint("lift", offset_pose(model, arm, 0.05, 0.05 * s, 0.0), 0.005, 5.0, "linear"),
            Waypoint(
                "place",
                offset_pose(model, arm, -0.05, -0.05 * s, 0.0),
                0.005,
                5.0,
                "free",
                "open",
                0.08,
                0.0,
            ),
        ),
    )


@cache
def robot() -> RobotModel:
    """The shipped R1-Lite, loaded once."""
    return load_robot_model()
