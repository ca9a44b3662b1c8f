"""The gripper's and the hand's links by name (without the arm's `{arm}_` prefix), and
where the hand's links lie in the tool frame (what a clearance height adds below the tool).
"""

import numpy as np
from numpy.typing import NDArray

from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

FINGER_LINKS = ("gripper_finger_link1", "gripper_finger_link2")
GRIPPER_LINKS = ("gripper_link", *FINGER_LINKS)
#: The arm link the gripper is mounted on.
WRIST_LINK = "arm_link6"
#: The links of the hand whose reach below the tool-centre point the clearance height adds
#: (the wrist camera sticks out 7.5 cm along the tool's z: below it when the tool is level).
CAMERA_LINK = "D405_link"
HAND_LINKS = (*GRIPPER_LINKS, CAMERA_LINK)
#: How far a hand link's shapes reach around its frame's origin [m] (a bound, not a fit).
HAND_LINK_RADIUS = 0.03


def hand_points(model: RobotModel, arm: str) -> Vector:
    """The origins of the hand's links (`HAND_LINKS`) in the arm's tool frame [m] (K x 3)."""
    q = model.configuration()
    tool = model.tcp_pose(q, arm).inverse()
    return np.array(
        [tool.apply(model.frame_pose(q, f"{arm}_{link}").position) for link in HAND_LINKS]
    )
