"""The camera rig: the 4 robot views of a built scene, their calibration, metric depth,
instance masks and the optional depth noise."""

import dataclasses
from collections.abc import Iterator

import mujoco
import numpy as np
import pytest

from maniskill.perception import Observation
from maniskill.robot import RobotModel
from maniskill.sim import MujocoRobot
from maniskill.sim.camera_errors import CaptureSettingError, UnknownCameraError
from maniskill.sim.camera_rig import CameraRig, instance_names
from maniskill.sim.depth_noise import DepthNoise
from maniskill.sim.scene_builder import BuiltScene, SceneInstance, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec
from tests.sim.scene_helpers import single_object_scene

TABLE_TOP = 0.75  # [m] robot.yaml workspace.table_height
MARKER_RADIUS = 0.008  # [m]


@pytest.fixture(scope="module")
def tabletop() -> BuiltScene:
    scene = build_scene(load_scene_spec(find_scene("tabletop")), seed=0)
    scene.settle(0.3)
    return scene


@pytest.fixture(scope="module")
def observation(tabletop: BuiltScene, robot_model: RobotModel) -> Observation:
    with CameraRig(tabletop, robot_model) as rig:
        return rig.capture()


def test_four_views_with_robot_yaml_sizes_and_kinds(observation: Observation) -> None:
    assert observation.view_names == ("head_left", "head_right", "wrist_left", "wrist_right")
    for name in ("head_left", "head_right"):
        view = observation.view(name)
        assert view.rgb.shape == (720, 1280, 3) and view.rgb.dtype == np.uint8
        assert view.depth is None  # RGB-only on the real robot
        assert view.segmentation is not None and view.segmentation.shape == (720, 1280)
        assert view.segmentation.dtype == np.int32
    for name in ("wrist_left", "wrist_right"):
        view = observation.view(name)
        assert view.rgb.shape == (360, 640, 3)
        assert view.depth is not None and view.depth.shape == (360, 640)
        assert view.depth.dtype == np.float32
        assert view.has_depth
    for view in observation.views:
        assert not view.rgb.flags.writeable
        assert view.rgb.std() > 10  # a picture, not a blank buffer
        assert view.joints.names[0] == "torso_joint1"


def test_intrinsics_follow_the_field_of_view(observation: Observation) -> None:
    head = observation.view("head_left").calibration
    assert head.fy == pytest.approx(360 / np.tan(np.radians(30.0)))
    assert head.fx == head.fy
    assert (head.cx, head.cy) == (639.5, 359.5)
    wrist = observation.view("wrist_right").calibration
    assert wrist.fy == pytest.approx(180 / np.tan(np.radians(29.0)))


def test_calibration_pose_is_fk_and_equals_mujocos_camera(
        tabletop: BuiltScene, observation: Observation, robot_model: RobotModel) -> None:
    sim = MujocoRobot(tabletop.model, tabletop.data)
    for view in observation.views:
        fk = robot_model.camera_pose(view.joints.as_dict(), view.name)
        mujoco_pose = sim.camera_pose(view.name, "base_link")
        position, angle = view.calibration.pose.distance_to(mujoco_pose)
        assert position < 1e-9 and angle < 1e-9, view.name
        assert view.calibration.pose.distance_to(fk) == (0.0, 0.0)
        assert view.calibration.pose.reference == "base_link"


def test_depth_is_metres_to_the_table_plane(observation: Observation) -> None:
    for name in ("wrist_left", "wrist_right"):
        view = observation.view(name)
        assert view.depth is not None and view.segmentation is not None
        table = view.segmentation == observation.instance_id("table")
        rows, columns = np.nonzero(table)
        assert rows.size > 10_000
        pixels = np.column_stack([columns, rows]).astype(float)
        points = view.calibration.deproject(pixels, view.depth[rows, columns])
        heights = points[:, 2] - TABLE_TOP
        # Expected depth: where each pixel's ray meets the plane z = 0.75 m.
        rays = view.calibration.pose.rotation @ view.calibration.rays(pixels).T
        expected = (TABLE_TOP - view.calibration.pose.position[2]) / rays[2]
        error = np.abs(view.depth[rows, columns] - expected)
        assert np.median(error) < 2e-4, name
        assert np.percentile(np.abs(heights), 99) < 1e-3, name
        assert 0.2 < float(np.median(view.depth[table])) < 0.4


def test_segmentation_names_the_objects(tabletop: BuiltScene, observation: Observation) -> None:
    names = observation.instances
    assert names[0] == "background"
    assert [names[i.index] for i in tabletop.instances] == list(tabletop.spec.ids)
    assert names[len(tabletop.instances) + 1] == "table"
    assert names[len(tabletop.instances) + 2] == "robot"
    assert observation.instance_id("red_lego") == tabletop.instance("red_lego").index
    for name in ("head_left", "head_right"):
        lego = observation.mask(name, "red_lego")
        assert 1000 < lego.sum() < 20_000, name
        # The brick is red: its pixels' red channel dominates.
        colours = observation.view(name).rgb[lego].astype(float)
        assert np.median(colours[:, 0] - colours[:, 1]) > 40
        assert observation.mask(name, "robot").sum() > 50_000


def test_segmentation_of_a_cloth_is_its_instance(robot_model: RobotModel) -> None:
    # The fold scene's towel lies flat in front of the robot, fixed, in the head's view.
    scene = build_scene(load_scene_spec(find_scene("functional_fold")), seed=0)
    with CameraRig(scene, robot_model, cameras=["head_left"], scale=0.5) as rig:
        observation = rig.capture()
    towel = observation.mask("head_left", "fold_towel")
    assert towel.sum() > 5000
    colours = observation.view("head_left").rgb[towel].astype(float)
    assert np.median(colours[:, 0] - colours[:, 2]) > 40  # orange


def _with_marker(scene: BuiltScene) -> BuiltScene:
    """`scene` plus a small sphere on a mocap body: a known, symmetric object."""
    spec = mujoco.MjSpec.from_string(scene.xml)
    body = spec.worldbody.add_body(name="marker", mocap=True)
    body.add_geom(name="marker/ball", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                  size=[MARKER_RADIUS, 0, 0], contype=0, conaffinity=0, rgba=[1, 1, 1, 1])
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:] = scene.data.qpos[: model.nq]
    mujoco.mj_forward(model, data)
    marker = SceneInstance(len(scene.instances) + 1, "marker", "marker", "test", ("marker",),
                           ("marker/ball",))
    return dataclasses.replace(scene, model=model, data=data,
                               instances=(*scene.instances, marker))


@pytest.fixture(scope="module")
def marked(robot_model: RobotModel) -> Iterator[tuple[BuiltScene, CameraRig]]:
    scene = _with_marker(single_object_scene("red_lego", x=0.55, y=0.35))
    with CameraRig(scene, robot_model) as rig:
        yield scene, rig


def _open_table_pixels(observation: Observation, name: str, count: int = 4
                       ) -> list[tuple[float, float]]:
    """Up to `count` pixels spread over view `name` whose surroundings show only table."""
    view = observation.view(name)
    assert view.segmentation is not None
    table = view.segmentation == observation.instance_id("table")
    height, width = table.shape
    margin = width // 16
    found = []
    for fv in (0.6, 0.2, -0.2, -0.6, 0.0, 0.4, -0.4):
        for fu in (-0.6, 0.6, 0.0, -0.3, 0.3):
            u = round((width - 1) / 2 + fu * width / 2)
            v = round((height - 1) / 2 + fv * height / 2)
            window = table[max(v - margin, 0):v + margin, max(u - margin, 0):u + margin]
            if window.size and window.all() and len(found) < count:
                found.append((float(u), float(v)))
    return found


def test_a_known_centre_reprojects_within_one_pixel(
        marked: tuple[BuiltScene, CameraRig]) -> None:
    """A small sphere 3 cm over the table: the calibration's projection of its centre is
    within 1 px of the centroid of its pixels in the segmentation."""
    scene, rig = marked
    first = rig.capture()
    mocap = int(scene.model.body("marker").mocapid[0])
    worst = 0.0
    for camera in rig.cameras:
        calibration = first.view(camera.name).calibration
        pixels = _open_table_pixels(first, camera.name)
        assert len(pixels) >= 3, camera.name
        for pixel in pixels:
            ray = calibration.pose.rotation @ calibration.rays(np.array([pixel]))[0]
            depth = (TABLE_TOP + 0.03 - calibration.pose.position[2]) / ray[2]
            centre = calibration.deproject(np.array([pixel]), np.array([depth]))[0]
            scene.data.mocap_pos[mocap] = centre
            observation = rig.capture([camera.name])
            rows, columns = np.nonzero(observation.mask(camera.name, "marker"))
            assert rows.size > 20, (camera.name, pixel)
            centroid = np.array([columns.mean(), rows.mean()])
            predicted = observation.view(camera.name).calibration.project(centre)[0]
            error = float(np.linalg.norm(centroid - predicted))
            worst = max(worst, error)
            assert error < 1.0, (camera.name, predicted, centroid)
    assert worst < 1.0


def test_scale_shrinks_images_and_focal_lengths(tabletop: BuiltScene,
                                                robot_model: RobotModel) -> None:
    with CameraRig(tabletop, robot_model, scale=0.25) as rig:
        observation = rig.capture()
    head = observation.view("head_right")
    assert head.rgb.shape == (180, 320, 3)
    assert head.calibration.fy == pytest.approx(90 / np.tan(np.radians(30.0)))
    wrist = observation.view("wrist_left")
    assert wrist.depth is not None and wrist.depth.shape == (90, 160)


def test_noise_is_off_by_default_and_seeded(tabletop: BuiltScene, robot_model: RobotModel,
                                            observation: Observation) -> None:
    exact = observation.view("wrist_left").depth
    assert exact is not None
    runs = []
    for _ in range(2):
        with CameraRig(tabletop, robot_model, cameras=["wrist_left"],
                       noise=DepthNoise(), seed=5) as rig:
            runs.append(rig.capture().view("wrist_left").depth)
    first, second = runs
    assert first is not None and second is not None
    np.testing.assert_array_equal(first, second)
    assert not np.array_equal(first, exact)
    valid = (first > 0) & (exact > 0)
    sigma = DepthNoise().sigma_per_m2 * exact[valid].astype(float) ** 2
    assert np.all(np.abs(first[valid] - exact[valid]) < 6 * sigma + 1e-6)
    assert 0.001 < 1 - valid.sum() / (exact > 0).sum() < 0.05  # some pixels dropped
    with CameraRig(tabletop, robot_model, cameras=["wrist_left"]) as rig:
        again = rig.capture().view("wrist_left").depth
    assert again is not None
    np.testing.assert_array_equal(again, exact)


def test_bad_settings_name_the_valid_choices(tabletop: BuiltScene,
                                             robot_model: RobotModel) -> None:
    with pytest.raises(UnknownCameraError) as unknown:
        CameraRig(tabletop, robot_model, cameras=["chest"])
    assert str(unknown.value) == ("unknown camera 'chest'; known: head_left, head_right, "
                                  "wrist_left, wrist_right")
    with pytest.raises(CaptureSettingError) as scale:
        CameraRig(tabletop, robot_model, scale=1.5)
    assert str(scale.value) == "scale = 1.5 is out of range; valid: 0 < scale <= 1"


def test_instance_names_cover_every_scene_object(tabletop: BuiltScene) -> None:
    names = instance_names(tabletop)
    assert len(names) == len(tabletop.instances) + 3
    assert sorted(names) == list(range(len(tabletop.instances) + 3))
