"""A picture of a built scene for people: offscreen MuJoCo from a free camera in front of
the table, looking back at the robot from above (set MUJOCO_GL=egl or osmesa on a machine
without a display)."""

from dataclasses import dataclass

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np

from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.scene_errors import SceneRenderError


@dataclass(frozen=True)
class OverviewCamera:
    """A free camera: it looks at `lookat` [m] (base_link) from `distance` [m], turned
    `azimuth` [deg] about z (180: from +x back towards the robot) and `elevation` [deg]."""

    lookat: tuple[float, float, float] = (0.36, 0.0, 0.86)
    distance: float = 1.3
    azimuth: float = 180.0
    elevation: float = -42.0


#: Named free cameras: the whole robot and table, or the objects from closer and higher.
VIEWS = {
    "overview": OverviewCamera(),
    "close": OverviewCamera(lookat=(0.43, 0.0, 0.76), distance=0.8, elevation=-62.0),
}


def render_overview(scene: BuiltScene, width: int = 640, height: int = 480,
                    camera: OverviewCamera = OverviewCamera()) -> np.ndarray:
    """The scene's current state as an H x W x 3 uint8 image.

    Raises:
        SceneRenderError: no offscreen GL context (MUJOCO_GL unset or its library missing),
            or a size larger than the model's offscreen buffer.
    """
    free = mujoco.MjvCamera()
    free.type = mujoco.mjtCamera.mjCAMERA_FREE
    free.lookat[:] = camera.lookat
    free.distance = camera.distance
    free.azimuth = camera.azimuth
    free.elevation = camera.elevation
    try:
        renderer = mujoco.Renderer(scene.model, height=height, width=width)
    except Exception as error:  # mujoco raises plain Exceptions for GL problems
        raise SceneRenderError(str(error)) from None
    try:
        renderer.update_scene(scene.data, camera=free)
        image: np.ndarray = renderer.render().copy()
    finally:
        renderer.close()
    return image
