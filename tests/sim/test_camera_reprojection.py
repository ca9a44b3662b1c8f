"""Points of a known object reproject into every camera's image within 1 px of where MuJoCo
renders them: the intrinsics of robot.yaml, the optical-frame pose of Pinocchio FK and the
MJCF's cameras (converted once by `flip_optical_mujoco`) are one and the same camera."""

from collections.abc import Iterator

import mujoco
import numpy as np
import pytest

from maniskill.robot import CameraSpec, Pose, RobotModel

MARKER_GROUP = 5  # only this geom group is drawn, so the robot hides no marker
RELATIVE_RADIUS = 0.015  # marker radius / its depth: ~9 px on the head cameras, ~5 on the wrist


@pytest.fixture(scope="module")
def marked_world(robot_model: RobotModel) -> tuple[mujoco.MjModel, int, int]:
    """The robot's MJCF plus one small sphere on a mocap body (moved between renders)."""
    spec = mujoco.MjSpec.from_file(str(robot_model.spec.mjcf_path))
    body = spec.worldbody.add_body(name="marker", mocap=True)
    body.add_geom(name="marker", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.01, 0, 0],
                  group=MARKER_GROUP, contype=0, conaffinity=0, rgba=[1, 1, 1, 1])
    model = spec.compile()
    return model, int(model.body("marker").mocapid[0]), int(model.geom("marker").id)


@pytest.fixture(scope="module")
def renderers(robot_model: RobotModel, marked_world: tuple[mujoco.MjModel, int, int]
              ) -> Iterator[dict[tuple[int, int], mujoco.Renderer]]:
    """One offscreen renderer per image size (making one costs more than rendering)."""
    sizes = {(camera.height, camera.width) for camera in robot_model.spec.cameras}
    made = {size: mujoco.Renderer(marked_world[0], *size) for size in sizes}
    yield made
    for renderer in made.values():
        renderer.close()


def _render(world: tuple[mujoco.MjModel, int, int], renderer: mujoco.Renderer, q: np.ndarray,
            joint_names: tuple[str, ...], camera: CameraSpec, centre: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """(marker mask, depth image [m]) of `camera` with the marker centred at `centre` (world)."""
    model, mocap, geom = world
    data = mujoco.MjData(model)
    for name, value in zip(joint_names, q, strict=True):
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
    data.mocap_pos[mocap] = centre
    radius = RELATIVE_RADIUS * float(np.linalg.norm(centre - _camera_origin(model, data, camera)))
    model.geom_size[geom, 0] = radius
    mujoco.mj_forward(model, data)
    option = mujoco.MjvOption()
    option.geomgroup[:] = 0
    option.geomgroup[MARKER_GROUP] = 1
    option.sitegroup[:] = 0  # sites (tool-centre points) would hide the marker too
    renderer.enable_segmentation_rendering()
    renderer.update_scene(data, camera=camera.name, scene_option=option)
    segmentation = renderer.render()
    renderer.disable_segmentation_rendering()
    renderer.enable_depth_rendering()
    renderer.update_scene(data, camera=camera.name, scene_option=option)
    depth = renderer.render()
    renderer.disable_depth_rendering()
    is_geom = segmentation[:, :, 1] == int(mujoco.mjtObj.mjOBJ_GEOM)
    mask = (segmentation[:, :, 0] == geom) & is_geom
    return mask, depth


def _camera_origin(model: mujoco.MjModel, data: mujoco.MjData, camera: CameraSpec) -> np.ndarray:
    mujoco.mj_forward(model, data)
    origin: np.ndarray = data.cam_xpos[model.camera(camera.name).id].copy()
    return origin


def _points(camera: CameraSpec, pose: Pose) -> Iterator[np.ndarray]:
    """A known object: marker centres spread over the view, in base_link [m]."""
    depth = 0.5 if camera.kind == "rgb" else 0.25
    for fx, fy in ((0.0, 0.0), (0.6, 0.5), (-0.7, 0.4), (0.5, -0.6), (-0.4, -0.7)):
        u = camera.cx + fx * camera.width / 2.0
        v = camera.cy + fy * camera.height / 2.0
        ray = np.array([(u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0])
        yield pose.apply(depth * ray)


def test_markers_reproject_within_one_pixel(
        robot_model: RobotModel, marked_world: tuple[mujoco.MjModel, int, int],
        renderers: dict[tuple[int, int], mujoco.Renderer]) -> None:
    rng = np.random.default_rng(7)
    configurations = [robot_model.home,
                      rng.uniform(robot_model.lower, robot_model.upper)]
    worst = 0.0
    for q in configurations:
        for camera in robot_model.spec.cameras:
            pose = robot_model.camera_pose(q, camera.name)
            for point in _points(camera, pose):
                renderer = renderers[(camera.height, camera.width)]
                mask, depth = _render(marked_world, renderer, q, robot_model.joint_names, camera,
                                      point)
                rows, columns = np.nonzero(mask)
                assert rows.size > 20, (camera.name, point)
                rendered = np.array([columns.mean(), rows.mean()])
                in_camera = pose.inverse().apply(point)
                predicted = camera.project(in_camera)[0]
                error = float(np.linalg.norm(rendered - predicted))
                worst = max(worst, error)
                assert error < 1.0, (camera.name, predicted, rendered)
                if camera.kind == "rgbd":
                    # Depth is the distance along the optical axis (z) to the sphere's front.
                    distance = float(np.linalg.norm(in_camera))
                    radius = RELATIVE_RADIUS * distance
                    expected = (distance - radius) * in_camera[2] / distance
                    v, u = np.round(predicted[::-1]).astype(int)
                    assert depth[v, u] == pytest.approx(expected, abs=1e-3)
    assert worst < 1.0


def test_a_point_on_the_optical_axis_is_at_the_principal_point(robot_model: RobotModel) -> None:
    for camera in robot_model.spec.cameras:
        pixel = camera.project(np.array([0.0, 0.0, 1.0]))[0]
        np.testing.assert_allclose(pixel, [camera.cx, camera.cy])
        assert np.isnan(camera.project(np.array([0.0, 0.0, -1.0]))).all()
