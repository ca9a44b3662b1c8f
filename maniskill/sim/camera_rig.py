"""The robot's cameras in a built scene: calibrated RGB, depth and instance masks.

`CameraRig(scene).capture()` renders every camera of robot.yaml (head left/right, wrist
left/right D405) offscreen (MUJOCO_GL=egl or osmesa on a machine without a display) and
returns an `Observation`, the only thing perception reads:

- RGB, H x W x 3 uint8, at robot.yaml's image size times `scale` (head 1280x720, wrist
  640x360 at scale 1).
- Depth [m] along the optical axis, float32, for RGB-D cameras only: the wrist D405s. The
  head cameras are RGB-only on the real robot, so their views carry no depth (None).
  `offscreen_camera` turns MuJoCo's normalised depth buffer into metres; pixels at the far
  clip plane (nothing there) read 0, "no depth", as a RealSense reports it. An optional
  `DepthNoise` adds a D405-like error and dropped pixels, seeded by `seed`.
- Segmentation, int32 instance ids: each scene object its `SceneInstance.index` (1..n, the
  scene file's order), the table n+1, the robot n+2, everything else (floor, nothing) 0;
  `Observation.instances` names them (the objects by their scene ids, "table", "robot",
  "background").
- Calibration: intrinsics from the camera's vertical field of view and the rendered size
  (square pixels, principal point at the image centre), and the optical frame's pose in
  base_link from Pinocchio forward kinematics of the joint state read at capture time
  (the MuJoCo camera is the same frame, converted once by `flip_optical_mujoco`; a test
  checks the two agree).
"""

import dataclasses
from collections.abc import Iterable
from types import TracebackType

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
from numpy.typing import NDArray

from maniskill.perception.observation import (
    BACKGROUND_ID,
    CameraCalibration,
    JointState,
    Observation,
    View,
)
from maniskill.robot.camera_spec import CameraSpec
from maniskill.robot.robot_model import RobotModel, load_robot_model
from maniskill.sim.camera_errors import CaptureSettingError, UnknownCameraError
from maniskill.sim.depth_noise import DepthNoise
from maniskill.sim.mujoco_model import MujocoRobot
from maniskill.sim.offscreen_camera import OffscreenCamera
from maniskill.sim.scene_builder import BuiltScene
from maniskill.sim.scene_errors import SceneRenderError

#: The names of the ids that are not scene objects.
TABLE_NAME = "table"
ROBOT_NAME = "robot"
BACKGROUND_NAME = "background"
_TABLE_BODY = "table"


def scaled_camera(camera: CameraSpec, scale: float) -> CameraSpec:
    """`camera` with its image size multiplied by `scale` (rounded to whole pixels); the
    field of view is kept, so the focal length scales too."""
    width = max(1, round(camera.width * scale))
    height = max(1, round(camera.height * scale))
    return dataclasses.replace(camera, width=width, height=height)


def instance_names(scene: BuiltScene) -> dict[int, str]:
    """Segmentation id → name for `scene`: objects 1..n, the table n+1, the robot n+2."""
    names = {BACKGROUND_ID: BACKGROUND_NAME}
    names.update({instance.index: instance.id for instance in scene.instances})
    count = len(scene.instances)
    names[count + 1] = TABLE_NAME
    names[count + 2] = ROBOT_NAME
    return names


def _id_tables(scene: BuiltScene, robot_root: str
               ) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
    """(per geom id, per flex id) the segmentation id of what it belongs to."""
    model = scene.model
    count = len(scene.instances)
    bodies = scene.body_instances().astype(np.int32)
    root = int(model.body(robot_root).id)
    bodies[np.asarray(model.body_rootid) == root] = count + 2
    bodies[int(model.body(_TABLE_BODY).id)] = count + 1
    geoms: NDArray[np.int32] = bodies[np.asarray(model.geom_bodyid, dtype=int)]
    flexes = np.zeros(model.nflex, dtype=np.int32)
    for flex in range(model.nflex):
        first_vertex_body = int(model.flex_vertbodyid[int(model.flex_vertadr[flex])])
        flexes[flex] = bodies[first_vertex_body]
    return geoms, flexes


class CameraRig:
    """Renders the robot's cameras in `scene`. Not frozen: it holds offscreen renderers (GL
    contexts); `close()` them, or use the rig as a context manager.

    `cameras` (default: all of robot.yaml's, in its order), `scale` (0 < scale <= 1) of
    every image size, `noise` (None: exact depth) seeded by `seed`, `shadows` on or off.

    Raises (constructor):
        UnknownCameraError: a camera robot.yaml does not have.
        CaptureSettingError: a scale outside 0 < scale <= 1.
        SceneRenderError: no offscreen GL context (MUJOCO_GL unset or its library missing),
            or an image larger than the model's offscreen buffer.
        RobotFileError: the robot's files are missing or malformed.
    """

    def __init__(self, scene: BuiltScene, robot: RobotModel | None = None,
                 cameras: Iterable[str] | None = None, scale: float = 1.0,
                 noise: DepthNoise | None = None, seed: int = 0, shadows: bool = True) -> None:
        self.scene = scene
        self.robot = load_robot_model() if robot is None else robot
        known = {camera.name: camera for camera in self.robot.spec.cameras}
        names = tuple(known) if cameras is None else tuple(cameras)
        for name in names:
            if name not in known:
                raise UnknownCameraError(name, known)
        if not 0.0 < scale <= 1.0:
            raise CaptureSettingError("scale", scale, "0 < scale <= 1")
        self.scale = scale
        self.cameras = tuple(scaled_camera(known[name], scale) for name in names)
        self.noise = noise
        self.shadows = shadows
        self._rng = np.random.default_rng(seed)
        self._sim = MujocoRobot(scene.model, scene.data)
        self._joint_addresses = np.array(
            [scene.model.jnt_qposadr[scene.model.joint(name).id]
             for name in self.robot.joint_names], dtype=int)
        self.instances = instance_names(scene)
        self._geom_ids, self._flex_ids = _id_tables(scene, self.robot.base_link)
        self._camera_ids = {camera.name: int(scene.model.camera(camera.name).id)
                            for camera in self.cameras}
        self._renderers: dict[tuple[int, int], OffscreenCamera] = {}
        try:
            for camera in self.cameras:
                size = (camera.width, camera.height)
                if size not in self._renderers:
                    self._renderers[size] = OffscreenCamera(scene.model, *size)
        except SceneRenderError:
            self.close()
            raise

    def __enter__(self) -> "CameraRig":
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Frees the renderers (their GL contexts); the rig cannot capture afterwards."""
        for renderer in self._renderers.values():
            renderer.close()
        self._renderers.clear()

    @property
    def camera_names(self) -> tuple[str, ...]:
        """The rig's cameras, in capture order."""
        return tuple(camera.name for camera in self.cameras)

    def joint_state(self) -> JointState:
        """The robot's joint positions now, in `RobotModel.joint_names` order [rad or m]."""
        return JointState(self.robot.joint_names, self.scene.data.qpos[self._joint_addresses])

    def calibration(self, camera: CameraSpec, joints: JointState) -> CameraCalibration:
        """The calibration of (scaled) `camera` at `joints`: intrinsics from its field of
        view and size, the optical frame's pose in base_link from forward kinematics."""
        pose = self.robot.camera_pose(joints.as_dict(), camera.name)
        return CameraCalibration(camera.name, camera.width, camera.height,
                                 camera.intrinsic_matrix, pose)

    def capture(self, cameras: Iterable[str] | None = None) -> Observation:
        """Renders the rig's cameras (or those of them named in `cameras`, in the rig's
        order) at the scene's current state.

        Raises:
            UnknownCameraError: a name that is not one of the rig's cameras.
            SceneRenderError: the rig was closed.
            ObservationError: the images do not fit together (a bug, not bad input).
        """
        if not self._renderers:
            raise SceneRenderError("the camera rig is closed")
        self._sim.forward()
        joints = self.joint_state()
        wanted = self.camera_names if cameras is None else tuple(cameras)
        for name in wanted:
            if name not in self.camera_names:
                raise UnknownCameraError(name, self.camera_names)
        views = tuple(self._view(camera, joints) for camera in self.cameras
                      if camera.name in wanted)
        return Observation(views, float(self.scene.data.time), self.instances)

    def _view(self, camera: CameraSpec, joints: JointState) -> View:
        renderer = self._renderers[(camera.width, camera.height)]
        frame = renderer.render(self.scene.data, self._camera_ids[camera.name],
                                depth=camera.kind == "rgbd", segmentation=True,
                                shadows=self.shadows)
        depth = frame.depth
        if depth is not None and self.noise is not None:
            depth = self.noise.apply(depth, self._rng)
        if frame.segments is None or frame.segment_objects is None:
            raise SceneRenderError(f"camera '{camera.name}' gave no segmentation")
        labels = self._labels(frame.segment_objects)[frame.segments]
        return View(camera.name, frame.rgb, depth, labels, self.calibration(camera, joints),
                    joints)

    def _labels(self, segment_objects: NDArray[np.int32]) -> NDArray[np.int32]:
        """The instance id of each segment, from its MuJoCo (object id, object type)."""
        ids, kinds = segment_objects[:, 0], segment_objects[:, 1]
        labels = np.full(ids.shape, BACKGROUND_ID, dtype=np.int32)
        geom = (kinds == int(mujoco.mjtObj.mjOBJ_GEOM)) & (ids >= 0)
        labels[geom] = self._geom_ids[ids[geom]]
        flex = (kinds == int(mujoco.mjtObj.mjOBJ_FLEX)) & (ids >= 0)
        labels[flex] = self._flex_ids[ids[flex]]
        return labels
