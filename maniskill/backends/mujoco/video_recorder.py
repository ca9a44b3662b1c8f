"""An MP4 of a run, from the free camera a person would choose (the overview of
`msf scene show`), written with imageio's FFmpeg (a binary from the imageio-ffmpeg wheel).

The file is written to a temporary name beside the target and moved there on `close`, so a
run that dies leaves no half-written video.
"""

import os
import tempfile
from pathlib import Path
from typing import Any

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]

from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.scene_render import VIEWS, OverviewCamera

#: Frames per second of the video.
FPS = 25
WIDTH, HEIGHT = 640, 480


class VideoRecorder:
    """Renders `scene` every 1/FPS s of simulated time into `path` (an .mp4).

    Raises (constructor):
        OSError: the folder of `path` does not exist or cannot be written.
        SceneRenderError: no offscreen GL context.
    """

    def __init__(self, scene: BuiltScene, path: Path, view: OverviewCamera = VIEWS["close"]
                 ) -> None:
        import imageio.v2 as imageio

        self.scene = scene
        self.path = path
        handle, temporary = tempfile.mkstemp(suffix=".mp4", prefix=f".{path.name}.",
                                             dir=path.parent)
        os.close(handle)
        os.chmod(temporary, 0o644)  # mkstemp makes it private; a video is for people
        self._temporary = Path(temporary)
        self._writer: Any = imageio.get_writer(str(self._temporary), fps=FPS,
                                               codec="libx264", macro_block_size=16,
                                               ffmpeg_log_level="error")
        self._renderer = mujoco.Renderer(scene.model, height=HEIGHT, width=WIDTH)
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self._camera.lookat[:] = view.lookat
        self._camera.distance = view.distance
        self._camera.azimuth = view.azimuth
        self._camera.elevation = view.elevation
        self._next = 0.0
        self.frames = 0

    def __call__(self) -> None:
        """Adds a frame when one is due (call after every control period)."""
        now = float(self.scene.data.time)
        if now + 1e-9 < self._next:
            return
        self._renderer.update_scene(self.scene.data, camera=self._camera)
        self._writer.append_data(self._renderer.render())
        self.frames += 1
        self._next = now + 1.0 / FPS

    def close(self, keep: bool = True) -> None:
        """Finishes the file and moves it into place (`keep`), or deletes it."""
        self._writer.close()
        self._renderer.close()
        if keep and self.frames:
            self._temporary.replace(self.path)
        else:
            self._temporary.unlink(missing_ok=True)
