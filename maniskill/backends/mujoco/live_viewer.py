"""MuJoCo's own interactive viewer on a running simulation (`msf run --viewer`).

The passive viewer shows the backend's model and data as they are; it is synced after
control periods and the run is slowed to real time, so that a person sees the motion as
the robot would make it. Closing the window does not stop the run.
"""

import os
import sys
import threading
import time

from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.scene_render import VIEWS, OverviewCamera

#: Frames per second of simulated time shown.
FPS = 30


class NoDisplay(RuntimeError):
    """The viewer needs a display and there is none (exit code 1: bad input)."""

    exit_code = 1


def display_error() -> str | None:
    """Why no window can be opened here (None: one can)."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        return ("--viewer needs a display and neither DISPLAY nor WAYLAND_DISPLAY is set; "
                "record the run with --record run.mp4 instead")
    return None


class LiveViewer:
    """Shows `scene` in MuJoCo's viewer from `view`, paced to real time.

    Raises (constructor):
        NoDisplay: there is no display to open a window on.
    """

    def __init__(self, scene: BuiltScene, view: OverviewCamera = VIEWS["close"]) -> None:
        reason = display_error()
        if reason is not None:
            raise NoDisplay(reason)
        import mujoco.viewer  # type: ignore[import-not-found, import-untyped, unused-ignore]

        self.scene = scene
        before = set(threading.enumerate())
        self._handle = mujoco.viewer.launch_passive(scene.model, scene.data,
                                                    show_left_ui=False, show_right_ui=False)
        # The viewer renders on a thread of its own; closing must wait for it, or the
        # process may end (and GLFW terminate) while it still draws into the window.
        self._threads = [t for t in threading.enumerate() if t not in before]
        with self._handle.lock():
            camera = self._handle.cam
            camera.type = mujoco.mjtCamera.mjCAMERA_FREE
            camera.lookat[:] = view.lookat
            camera.distance = view.distance
            camera.azimuth = view.azimuth
            camera.elevation = view.elevation
        self._started_wall = time.perf_counter()
        self._started_sim = float(scene.data.time)
        self._next = self._started_sim
        self.frames = 0

    @property
    def open(self) -> bool:
        """Whether the window is still open (a person may close it)."""
        return bool(self._handle.is_running())

    def __call__(self) -> None:
        """Shows a frame when one is due, after waiting for the wall clock to catch up."""
        now = float(self.scene.data.time)
        if now + 1e-9 < self._next or not self.open:
            return
        ahead = (now - self._started_sim) - (time.perf_counter() - self._started_wall)
        if ahead > 0:
            time.sleep(ahead)
        self._handle.sync()
        self.frames += 1
        self._next = now + 1.0 / FPS

    def close(self, timeout: float = 5.0) -> None:
        """Closes the window and waits up to `timeout` [s] for the viewer's thread."""
        self._handle.close()
        for thread in self._threads:
            thread.join(timeout)
