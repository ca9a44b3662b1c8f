"""The observation records perception reads: checks on construction, projection through a
calibration, and lookups with their exact errors."""

import numpy as np
import pytest

from maniskill.perception import (
    CameraCalibration,
    JointState,
    Observation,
    ObservationError,
    UnknownViewError,
    View,
)
from maniskill.robot import Pose

K = np.array([[100.0, 0.0, 31.5], [0.0, 100.0, 23.5], [0.0, 0.0, 1.0]])
# A camera 1 m above base_link looking straight down (optical z = -z, x = -y, y = -x).
DOWN = Pose("cam_optical", "base_link", [0.0, 0.0, 1.0],
            np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]))


def _calibration(name: str = "cam") -> CameraCalibration:
    return CameraCalibration(name, 64, 48, K, DOWN)


def _view(name: str = "cam", depth: bool = True, labels: int = 1) -> View:
    rgb = np.zeros((48, 64, 3), dtype=np.uint8)
    segmentation = np.zeros((48, 64), dtype=np.int32)
    segmentation[10:20, 10:20] = labels
    return View(name, rgb, np.full((48, 64), 0.5, dtype=np.float32) if depth else None,
                segmentation, _calibration(name), JointState(("j1", "j2"), np.array([0.1, 0.2])))


def test_project_and_deproject_are_inverse() -> None:
    calibration = _calibration()
    assert (calibration.fx, calibration.fy, calibration.cx, calibration.cy) == (
        100.0, 100.0, 31.5, 23.5)
    # The point under the camera is at the principal point.
    np.testing.assert_allclose(calibration.project(np.array([0.0, 0.0, 0.0])), [[31.5, 23.5]])
    # 0.1 m forward (+x) in base_link is up the image (-v): optical y = -x.
    np.testing.assert_allclose(calibration.project(np.array([0.1, 0.0, 0.0])), [[31.5, 13.5]])
    pixels = np.array([[0.0, 0.0], [63.0, 47.0], [20.0, 30.0]])
    points = calibration.deproject(pixels, np.array([1.0, 0.5, 0.25]))
    np.testing.assert_allclose(calibration.project(points), pixels, atol=1e-9)
    np.testing.assert_allclose(points[:, 2], [0.0, 0.5, 0.75])
    assert np.isnan(calibration.project(np.array([0.0, 0.0, 2.0]))).all()  # behind


def test_arrays_are_read_only_copies() -> None:
    view = _view()
    assert not view.rgb.flags.writeable
    assert view.depth is not None and not view.depth.flags.writeable
    assert not view.calibration.intrinsics.flags.writeable
    assert not view.joints.positions.flags.writeable
    assert view.joints.as_dict() == {"j1": 0.1, "j2": 0.2}


def test_observation_lookups() -> None:
    observation = Observation((_view("a"), _view("b", depth=False)), 1.5,
                              {0: "background", 1: "red_lego"})
    assert observation.view_names == ("a", "b")
    assert observation.view("b").depth is None
    assert not observation.view("b").has_depth
    assert observation.instance_id("red_lego") == 1
    assert observation.mask("a", "red_lego").sum() == 100
    with pytest.raises(UnknownViewError) as view:
        observation.view("c")
    assert str(view.value) == "unknown view 'c'; known: a, b"
    with pytest.raises(UnknownViewError) as instance:
        observation.instance_id("cup")
    assert str(instance.value) == "unknown instance 'cup'; known: background, red_lego"


@pytest.mark.parametrize(("build", "message"), [
    (lambda: CameraCalibration("cam", 0, 48, K, DOWN),
     "calibration 'cam': field 'width/height': 0x48 px is not a positive size"),
    (lambda: CameraCalibration("cam", 64, 48, np.eye(2), DOWN),
     "calibration 'cam': field 'intrinsics': not a pinhole matrix [[fx, s, cx], [0, fy, cy], "
     "[0, 0, 1]]: [[1.0, 0.0], [0.0, 1.0]]"),
    (lambda: CameraCalibration("cam", 64, 48, K, Pose("cam", "world", [0, 0, 0], np.eye(3))),
     "calibration 'cam': field 'pose': given in 'world', expected 'base_link'"),
    (lambda: View("cam", np.zeros((48, 64), dtype=np.uint8), None, None, _calibration(),
                  JointState((), np.zeros(0))),
     "view 'cam': field 'rgb': expected 48x64x3 uint8, got 48x64 uint8"),
    (lambda: View("cam", np.zeros((48, 64, 3), dtype=np.uint8),
                  np.zeros((48, 64)), None, _calibration(), JointState((), np.zeros(0))),
     "view 'cam': field 'depth': expected 48x64 float32 [m], got 48x64 float64"),
    (lambda: View("cam", np.zeros((48, 64, 3), dtype=np.uint8), None,
                  np.zeros((48, 64), dtype=np.int64), _calibration(), JointState((), np.zeros(0))),
     "view 'cam': field 'segmentation': expected 48x64 int32, got 48x64 int64"),
    (lambda: View("head", np.zeros((48, 64, 3), dtype=np.uint8), None, None, _calibration(),
                  JointState((), np.zeros(0))),
     "view 'head': field 'calibration': is for camera 'cam'"),
    (lambda: JointState(("a",), np.array([np.nan])),
     "joint state: field 'positions': expected 1 finite values, got shape (1,)"),
    (lambda: Observation((), 0.0, {}), "observation: field 'views': no views"),
    (lambda: Observation((_view("a"), _view("a")), 0.0, {0: "background", 1: "x"}),
     "observation: field 'views': a camera twice: ['a', 'a']"),
    (lambda: Observation((_view("a", labels=7),), 0.0, {0: "background"}),
     "observation: field 'instances': view 'a' has ids without a name: [7]"),
])
def test_inconsistent_records_are_refused(build: object, message: str) -> None:
    with pytest.raises(ObservationError) as error:
        build()  # type: ignore[operator]
    assert str(error.value) == message
