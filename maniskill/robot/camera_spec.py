"""A camera of the robot: where it is mounted and its pinhole intrinsics (optical frame)."""

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from maniskill.robot.frame_offset import FrameOffset

CameraKind = Literal["rgb", "rgbd"]


@dataclass(frozen=True)
class CameraSpec:
    """One camera: `mount` link, `optical` frame (z forward, x right, y down) and image size.

    Pixels are square and the principal point is the image centre; pixel coordinates
    (u, v) put the centre of the top-left pixel at (0, 0) (OpenCV). `housing` [m] are
    the half sizes (optical axes) of the box drawn just behind the optical centre;
    `depth_range` [m] is (near, far) for an RGB-D camera, None for RGB only.
    """

    name: str
    kind: CameraKind
    mount: str
    optical: FrameOffset
    width: int
    height: int
    fovy_deg: float
    housing: tuple[float, float, float]
    depth_range: tuple[float, float] | None = None

    @property
    def optical_frame(self) -> str:
        """The name of the optical frame (a link of the URDF)."""
        return self.optical.name

    @property
    def fy(self) -> float:
        """Focal length [px] (vertical and horizontal: square pixels)."""
        return (self.height / 2.0) / math.tan(math.radians(self.fovy_deg) / 2.0)

    @property
    def fx(self) -> float:
        """Focal length [px] along image x."""
        return self.fy

    @property
    def cx(self) -> float:
        """Principal point [px] along image x."""
        return (self.width - 1) / 2.0

    @property
    def cy(self) -> float:
        """Principal point [px] along image y."""
        return (self.height - 1) / 2.0

    @property
    def fovx_deg(self) -> float:
        """The horizontal field of view [deg] that the square pixels give."""
        return math.degrees(2.0 * math.atan((self.width / 2.0) / self.fx))

    @property
    def intrinsic_matrix(self) -> NDArray[np.float64]:
        """K (3x3), mapping optical-frame points to homogeneous pixels."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def project(self, points_optical: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pixels (u, v) [px] of points (Nx3 or 3,) given in the optical frame [m].

        Points at or behind the camera (z <= 0) give NaN.
        """
        points = np.atleast_2d(np.asarray(points_optical, dtype=float))
        z = points[:, 2]
        safe = np.where(z > 0.0, z, np.nan)
        u = self.fx * points[:, 0] / safe + self.cx
        v = self.fy * points[:, 1] / safe + self.cy
        pixels: NDArray[np.float64] = np.stack([u, v], axis=1)
        return pixels
