"""What a robot sees: calibrated camera views and the joint state they were taken at.

These records are perception's only input: images, depth, instance masks (the renderer's,
standing in for a promptable segmenter), each camera's calibration and the joint state.
Nothing here refers to the simulator or to object poses. Camera calibrations are for the
optical frame (z forward, x right, y down, as ROS and OpenCV), posed in `base_link`; pixel
(u, v) = (0, 0) is the centre of the top-left pixel. Arrays are copied and read-only.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.perception.errors import ObservationError, UnknownViewError
from maniskill.read_only_array import read_only_array
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]

#: The frame every calibration pose is expressed in.
BASE_FRAME = "base_link"
#: Instance id of pixels that show no object, table or robot (the floor, the far plane).
BACKGROUND_ID = 0


def _unnamed(labels: NDArray[np.int32], names: Mapping[int, str]) -> list[int]:
    """The ids in `labels` that `names` lacks, sorted."""
    low, high = int(labels.min()), int(labels.max())
    known = np.zeros(high - low + 1, dtype=bool)
    for ident in names:
        if low <= ident <= high:
            known[ident - low] = True
    if known.all():
        return []
    present = np.bincount((labels - low).ravel(), minlength=known.size) > 0
    return [int(i) + low for i in np.flatnonzero(present & ~known)]


@dataclass(frozen=True, eq=False)
class JointState:
    """The robot's joint positions [rad or m] by name at one instant (`positions[i]` for
    `names[i]`).

    Raises:
        ObservationError: names repeat, or positions are not one finite value per name.
    """

    names: tuple[str, ...]
    positions: Vector = field(repr=False)

    def __post_init__(self) -> None:
        names = tuple(self.names)
        positions = np.asarray(self.positions, dtype=float)
        if len(set(names)) != len(names):
            raise ObservationError("joint state", "names", "a joint is named twice")
        if positions.shape != (len(names),) or not np.all(np.isfinite(positions)):
            raise ObservationError("joint state", "positions",
                                   f"expected {len(names)} finite values, got shape "
                                   f"{positions.shape}")
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "positions", read_only_array(positions))

    def as_dict(self) -> dict[str, float]:
        """Joint name → position [rad or m]."""
        return {name: float(value) for name, value in zip(self.names, self.positions,
                                                          strict=True)}


@dataclass(frozen=True, eq=False)
class CameraCalibration:
    """A pinhole camera at capture time: image size [px], intrinsics `K` (3x3) [px] and
    `pose`, the optical frame in `base_link` (computed from forward kinematics of the joint
    state the view was taken at).

    Raises:
        ObservationError: a size that is not positive, a K that is not a finite upper-
            triangular pinhole matrix, or a pose not expressed in base_link.
    """

    name: str
    width: int
    height: int
    intrinsics: Vector = field(repr=False)
    pose: Pose

    def __post_init__(self) -> None:
        what = f"calibration '{self.name}'"
        if self.width <= 0 or self.height <= 0:
            raise ObservationError(what, "width/height",
                                   f"{self.width}x{self.height} px is not a positive size")
        k = np.asarray(self.intrinsics, dtype=float)
        if (k.shape != (3, 3) or not np.all(np.isfinite(k)) or k[0, 0] <= 0 or k[1, 1] <= 0
                or not np.allclose(k[1:, 0], 0.0) or k[2, 1] != 0.0 or k[2, 2] != 1.0):
            raise ObservationError(what, "intrinsics",
                                   f"not a pinhole matrix [[fx, s, cx], [0, fy, cy], [0, 0, 1]]:"
                                   f" {k.tolist()}")
        if self.pose.reference != BASE_FRAME:
            raise ObservationError(what, "pose", f"given in '{self.pose.reference}', expected "
                                   f"'{BASE_FRAME}'")
        object.__setattr__(self, "intrinsics", read_only_array(k))

    @property
    def fx(self) -> float:
        """Focal length along image x [px]."""
        return float(self.intrinsics[0, 0])

    @property
    def fy(self) -> float:
        """Focal length along image y [px]."""
        return float(self.intrinsics[1, 1])

    @property
    def cx(self) -> float:
        """Principal point along image x [px]."""
        return float(self.intrinsics[0, 2])

    @property
    def cy(self) -> float:
        """Principal point along image y [px]."""
        return float(self.intrinsics[1, 2])

    def project(self, points: Vector) -> Vector:
        """Pixels (u, v) [px], N x 2, of points (N x 3 or 3,) given in base_link [m]; points at
        or behind the camera (optical z <= 0) give NaN."""
        optical = np.atleast_2d(self.pose.inverse().apply(np.asarray(points, dtype=float)))
        z = optical[:, 2]
        safe = np.where(z > 0.0, z, np.nan)
        homogeneous = optical / safe[:, None]
        pixels: Vector = (homogeneous @ self.intrinsics.T)[:, :2]
        return pixels

    def rays(self, pixels: Vector) -> Vector:
        """For pixels (u, v) [px] (N x 2), the optical-frame directions with z = 1 (N x 3):
        a pixel with depth d [m] (distance along the optical axis) is at d · ray."""
        uv = np.atleast_2d(np.asarray(pixels, dtype=float))
        homogeneous = np.column_stack([uv, np.ones(len(uv))])
        directions: Vector = homogeneous @ np.linalg.inv(self.intrinsics).T
        return directions

    def deproject(self, pixels: Vector, depth: Vector) -> Vector:
        """The points in base_link [m] (N x 3) of pixels (u, v) [px] (N x 2) at depth [m]
        (N,), the distance along the optical axis."""
        distances = np.asarray(depth, dtype=float).reshape(-1, 1)
        return self.pose.apply(self.rays(pixels) * distances)


@dataclass(frozen=True, eq=False)
class View:
    """One camera's images at one instant.

    `rgb` H x W x 3 uint8; `depth` H x W float32 [m] along the optical axis (0 where the
    camera gives no depth) or None for an RGB-only camera; `segmentation` H x W int32 instance
    ids (see `Observation.instances`) or None; `calibration` of size W x H; `joints` the joint
    state at capture time.

    Raises:
        ObservationError: an image whose shape or dtype does not match the calibration.
    """

    name: str
    rgb: NDArray[np.uint8] = field(repr=False)
    depth: NDArray[np.float32] | None = field(repr=False)
    segmentation: NDArray[np.int32] | None = field(repr=False)
    calibration: CameraCalibration
    joints: JointState = field(repr=False)

    def __post_init__(self) -> None:
        what = f"view '{self.name}'"
        if self.calibration.name != self.name:
            raise ObservationError(what, "calibration",
                                   f"is for camera '{self.calibration.name}'")
        size = (self.calibration.height, self.calibration.width)
        rgb = np.asarray(self.rgb)
        if rgb.shape != (*size, 3) or rgb.dtype != np.uint8:
            raise ObservationError(what, "rgb", f"expected {size[0]}x{size[1]}x3 uint8, got "
                                   f"{'x'.join(map(str, rgb.shape))} {rgb.dtype}")
        object.__setattr__(self, "rgb", read_only_array(rgb, dtype=np.uint8))
        if self.depth is not None:
            depth = np.asarray(self.depth)
            if depth.shape != size or depth.dtype != np.float32:
                raise ObservationError(what, "depth", f"expected {size[0]}x{size[1]} float32 "
                                       f"[m], got {'x'.join(map(str, depth.shape))} "
                                       f"{depth.dtype}")
            object.__setattr__(self, "depth", read_only_array(depth, dtype=np.float32))
        if self.segmentation is not None:
            labels = np.asarray(self.segmentation)
            if labels.shape != size or labels.dtype != np.int32:
                raise ObservationError(what, "segmentation", f"expected {size[0]}x{size[1]} "
                                       f"int32, got {'x'.join(map(str, labels.shape))} "
                                       f"{labels.dtype}")
            object.__setattr__(self, "segmentation", read_only_array(labels, dtype=np.int32))

    @property
    def has_depth(self) -> bool:
        """Whether the camera gives depth (the wrist D405s do; the head cameras do not)."""
        return self.depth is not None


@dataclass(frozen=True, eq=False)
class Observation:
    """The views of every camera taken at simulation or robot `time` [s], and `instances`,
    the instance id → name map of their segmentation images (0 is the background).

    Raises:
        ObservationError: no views, two views of one camera, a segmentation id missing
            from `instances`, or a name given to two ids.
    """

    views: tuple[View, ...]
    time: float
    instances: Mapping[int, str]

    def __post_init__(self) -> None:
        views = tuple(self.views)
        names = [view.name for view in views]
        if not views:
            raise ObservationError("observation", "views", "no views")
        if len(set(names)) != len(names):
            raise ObservationError("observation", "views", f"a camera twice: {names}")
        instances = {int(k): str(v) for k, v in self.instances.items()}
        if len(set(instances.values())) != len(instances):
            raise ObservationError("observation", "instances", "a name is given to two ids")
        for view in views:
            if view.segmentation is None:
                continue
            unknown = _unnamed(view.segmentation, instances)
            if unknown:
                raise ObservationError("observation", "instances",
                                       f"view '{view.name}' has ids without a name: {unknown}")
        object.__setattr__(self, "views", views)
        object.__setattr__(self, "instances", instances)

    @property
    def view_names(self) -> tuple[str, ...]:
        """The cameras, in capture order."""
        return tuple(view.name for view in self.views)

    def view(self, name: str) -> View:
        """The view of camera `name`.

        Raises:
            UnknownViewError: no such view (the known ones listed).
        """
        for view in self.views:
            if view.name == name:
                return view
        raise UnknownViewError(name, self.view_names)

    def instance_id(self, name: str) -> int:
        """The segmentation id of instance `name`.

        Raises:
            UnknownViewError: no such instance (the known ones listed).
        """
        for ident, known in self.instances.items():
            if known == name:
                return ident
        raise UnknownViewError(name, self.instances.values(), kind="instance")

    def mask(self, view: str, name: str) -> NDArray[np.bool_]:
        """The pixels of view `view` that show instance `name` (all False without masks).

        Raises:
            UnknownViewError: no such view or instance.
        """
        shown = self.view(view)
        ident = self.instance_id(name)
        if shown.segmentation is None:
            return np.zeros((shown.calibration.height, shown.calibration.width), dtype=bool)
        result: NDArray[np.bool_] = shown.segmentation == ident
        return result
