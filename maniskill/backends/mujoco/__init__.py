"""The MuJoCo backend: compiled steps played on the simulated R1-Lite (the only other place
besides `maniskill/sim/` that imports mujoco)."""

from maniskill.backends.mujoco.mujoco_backend import MujocoBackend
from maniskill.backends.mujoco.video_recorder import VideoRecorder

__all__ = ["MujocoBackend", "VideoRecorder"]
