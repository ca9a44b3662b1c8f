"""Perception: what the robot sees (calibrated views) and, later, grounding keypoints in it.

Perception reads only `Observation`s: images, depth, instance masks, calibrations and joint
states, never object poses from the simulator.
"""

from maniskill.perception.errors import ObservationError, PerceptionError, UnknownViewError
from maniskill.perception.observation import (
    BACKGROUND_ID,
    BASE_FRAME,
    CameraCalibration,
    JointState,
    Observation,
    View,
)

__all__ = [
    "BACKGROUND_ID",
    "BASE_FRAME",
    "CameraCalibration",
    "JointState",
    "Observation",
    "ObservationError",
    "PerceptionError",
    "UnknownViewError",
    "View",
]
