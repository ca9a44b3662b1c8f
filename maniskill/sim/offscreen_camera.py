"""One offscreen MuJoCo framebuffer that renders a model camera's colour, depth and ids.

A frame takes at most two GL passes: the colour image (with lights and shadows), and,
when depth or segmentation is asked for, one pass with MuJoCo's segmentation colouring
(each drawn geom in a unique flat colour) whose colour buffer gives the object under each
pixel and whose depth buffer gives the depth. The depth buffer is MuJoCo's reversed-Z
window depth (1 at the near plane, 0 at the far plane); `metric_depth` undoes the
perspective projection into metres along the optical axis, 0 where nothing was drawn.
Set MUJOCO_GL=egl (or osmesa) on a machine without a display.
"""

from dataclasses import dataclass

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
from numpy.typing import NDArray

from maniskill.sim.scene_errors import SceneRenderError


@dataclass(frozen=True, eq=False)
class Frame:
    """One rendered camera image: `rgb` H x W x 3 uint8, `depth` H x W float32 [m] (0: no
    surface) or None, and the segmentation or None: `segments` H x W int32, the segment
    each pixel shows (0: nothing), and `segment_objects` (segments x 2), each segment's
    MuJoCo object id and `mjtObj` type (row 0, nothing: -1, -1)."""

    rgb: NDArray[np.uint8]
    depth: NDArray[np.float32] | None
    segments: NDArray[np.int32] | None
    segment_objects: NDArray[np.int32] | None

    def object_ids(self) -> tuple[NDArray[np.int32], NDArray[np.int32]] | None:
        """(object id, object type) per pixel (H x W each, -1 for nothing), or None."""
        if self.segments is None or self.segment_objects is None:
            return None
        mapped = self.segment_objects[self.segments]
        return mapped[:, :, 0], mapped[:, :, 1]


def metric_depth(window: NDArray[np.float32], near: float, far: float
                 ) -> NDArray[np.float32]:
    """Metres along the optical axis of a reversed-Z depth buffer (`window` in 0..1, 1 at
    `near` [m], 0 at `far` [m]); pixels at the far plane (nothing drawn) give 0."""
    z = window.astype(np.float64)
    # glFrustum's c and d, remapped for MuJoCo's reversed-Z ([0, 1], near at 1).
    c = -0.5 * (-(far + near) / (far - near)) - 0.5
    d = -0.5 * (-(2.0 * far * near) / (far - near))
    with np.errstate(divide="ignore"):
        metres = d / (z + c)
    result: NDArray[np.float32] = np.where(z > 0.0, metres, 0.0).astype(np.float32)
    return result


class OffscreenCamera:
    """A GL context, MuJoCo render context and scene for images of `width` x `height` [px]
    of `model`. Not frozen: it owns GL resources; call `close()`.

    Raises (constructor):
        SceneRenderError: no offscreen GL context (MUJOCO_GL unset or its library missing),
            or a size larger than the model's offscreen buffer (`visual/global offwidth`).
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int) -> None:
        buffer = (int(model.vis.global_.offwidth), int(model.vis.global_.offheight))
        if width > buffer[0] or height > buffer[1]:
            raise SceneRenderError(f"{width}x{height} px is larger than the model's offscreen "
                                   f"buffer {buffer[0]}x{buffer[1]}")
        self.model = model
        self.width = width
        self.height = height
        self._gl: mujoco.GLContext | None = None
        self._context: mujoco.MjrContext | None = None
        try:
            self._gl = mujoco.GLContext(width, height)
            self._gl.make_current()
            self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as error:  # mujoco raises plain Exceptions for GL problems
            self.close()
            raise SceneRenderError(str(error)) from None
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=10000)
        self._option = mujoco.MjvOption()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._rect = mujoco.MjrRect(0, 0, width, height)
        extent = float(model.stat.extent)
        self.near = float(model.vis.map.znear) * extent
        self.far = float(model.vis.map.zfar) * extent

    def close(self) -> None:
        """Frees the render context, then the GL context."""
        if self._context is not None and self._gl is not None:
            self._gl.make_current()
            self._context.free()
        self._context = None
        if self._gl is not None:
            self._gl.free()
        self._gl = None

    def render(self, data: mujoco.MjData, camera_id: int, depth: bool, segmentation: bool,
               shadows: bool = True) -> Frame:
        """The image of model camera `camera_id` at `data`'s state (its positions must be
        current: run forward kinematics first), with depth and ids when asked for.

        Raises:
            SceneRenderError: the camera was closed.
        """
        if self._context is None or self._gl is None:
            raise SceneRenderError("the offscreen camera is closed")
        self._gl.make_current()
        self._camera.fixedcamid = camera_id
        mujoco.mjv_updateScene(self.model, data, self._option, None, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        flags = self._scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(shadows)
        rgb = np.empty((self.height, self.width, 3), dtype=np.uint8)
        mujoco.mjr_render(self._rect, self._scene, self._context)
        mujoco.mjr_readPixels(rgb, None, self._rect, self._context)
        frame = Frame(np.flipud(rgb).copy(), None, None, None)
        if not (depth or segmentation):
            return frame
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        try:
            colours = np.empty((self.height, self.width, 3), dtype=np.uint8)
            window = np.empty((self.height, self.width), dtype=np.float32) if depth else None
            mujoco.mjr_render(self._rect, self._scene, self._context)
            mujoco.mjr_readPixels(colours, window, self._rect, self._context)
        finally:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
        metres = None if window is None else metric_depth(np.flipud(window), self.near,
                                                          self.far)
        if not segmentation:
            return Frame(frame.rgb, metres, None, None)
        segments, objects = self._segments(np.flipud(colours))
        return Frame(frame.rgb, metres, segments, objects)

    def _segments(self, colours: NDArray[np.uint8]
                  ) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
        """The segment per pixel from the segmentation colours (segid + 1 as a 24-bit
        little-endian number; 0 is nothing) and each segment's (object id, type)."""
        segment = colours[:, :, 0].astype(np.int32)
        segment |= colours[:, :, 1].astype(np.int32) << 8
        segment |= colours[:, :, 2].astype(np.int32) << 16
        count = int(self._scene.ngeom)
        table = np.full((count + 2, 2), -1, dtype=np.int32)
        for k in range(count):
            geom = self._scene.geoms[k]
            if geom.segid >= 0:
                table[geom.segid + 1] = (geom.objid, geom.objtype)
        np.minimum(segment, count + 1, out=segment)
        return segment, table
