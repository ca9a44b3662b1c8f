"""Keypoints projected with a view's calibration to the pixels computed by hand, drawn in
their label's colour where they fall, and those behind the camera or outside the image
listed, not drawn."""

import imageio.v3 as iio
import numpy as np
import pytest

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep
from maniskill.perception.keypoint_overlay import (
    NORMAL_LENGTH,
    Visibility,
    draw_keypoints,
    label_colours,
    project_keypoints,
)
from maniskill.perception.observation import CameraCalibration, JointState, View
from maniskill.robot.pose import Pose

WIDTH, HEIGHT, FOCAL = 160, 120, 200.0


def _looking_down() -> CameraCalibration:
    """A camera 1 m above base_link's origin looking straight down: optical x along +x,
    y along -y, z along -z; fx = fy = 200 px, principal point at the image centre."""
    rotation = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    intrinsics = np.array([[FOCAL, 0.0, (WIDTH - 1) / 2], [0.0, FOCAL, (HEIGHT - 1) / 2],
                           [0.0, 0.0, 1.0]])
    pose = Pose("down_optical", "base_link", np.array([0.0, 0.0, 1.0]), rotation)
    return CameraCalibration("down", WIDTH, HEIGHT, intrinsics, pose)


def test_a_keypoint_projects_to_the_pixel_computed_by_hand() -> None:
    # (0.1, 0.05, 0.5) is (0.1, -0.05, 0.5) in the optical frame:
    # u = 200 * 0.1 / 0.5 + 79.5 = 119.5, v = 200 * -0.05 / 0.5 + 59.5 = 39.5.
    # Its normal along +x ends 30 mm further: u = 200 * 0.13 / 0.5 + 79.5 = 131.5.
    keypoint = GroundedKeypoint("grasp_left", np.array([0.1, 0.05, 0.5]),
                                np.array([1.0, 0.0, 0.0]))
    (projected,) = project_keypoints(_looking_down(), [keypoint])
    assert projected.visibility is Visibility.shown
    assert projected.pixel == pytest.approx((119.5, 39.5))
    assert projected.normal_end == pytest.approx(
        (FOCAL * (0.1 + NORMAL_LENGTH) / 0.5 + 79.5, 39.5))


def test_points_behind_the_camera_or_outside_the_image_are_not_shown() -> None:
    keypoints = [GroundedKeypoint("above", np.array([0.0, 0.0, 1.2])),
                 GroundedKeypoint("aside", np.array([0.5, 0.0, 0.5])),
                 GroundedKeypoint("corner", np.array([-0.2, 0.15, 0.5]))]
    above, aside, corner = project_keypoints(_looking_down(), keypoints)
    assert (above.visibility, above.pixel) == (Visibility.behind, None)
    assert aside.visibility is Visibility.outside
    assert aside.pixel == pytest.approx((279.5, 59.5))
    # u = -80 + 79.5 = -0.5, v = -60 + 59.5 = -0.5: the top-left pixel's outer corner.
    assert corner.visibility is Visibility.shown
    assert corner.pixel == pytest.approx((-0.5, -0.5))


def test_labels_keep_the_colour_of_their_first_appearance() -> None:
    colours = label_colours(["grasp_left", "grasp_right", "grasp_left", "target_point"])
    assert list(colours) == ["grasp_left", "grasp_right", "target_point"]
    assert len(set(colours.values())) == 3


def test_the_picture_has_the_marker_in_the_labels_colour_at_its_pixel() -> None:
    calibration = _looking_down()
    view = View("down", np.full((HEIGHT, WIDTH, 3), 128, dtype=np.uint8), None, None,
                calibration, JointState(("joint",), np.zeros(1)))
    step = GroundedStep(3, "Grasp", None, {}, "hash", (
        GroundedKeypoint("grasp_left", np.array([0.1, 0.05, 0.5])),
        GroundedKeypoint("above", np.array([0.0, 0.0, 1.2]))), None, None)
    colours = label_colours(k.label for k in step.keypoints)
    picture = draw_keypoints(view, step, colours)
    image = iio.imread(picture.png)
    assert image.shape[:2] == (HEIGHT, WIDTH)
    expected = np.array(colours["grasp_left"]) * 255.0
    assert np.abs(image[40, 120, :3] - expected).max() < 12
    assert np.abs(image[70, 20, :3].astype(int) - 128).max() < 3  # the image elsewhere
    assert (picture.view, picture.step) == ("down", 3)
    assert [(p.label, p.visibility) for p in picture.hidden] == [("above", Visibility.behind)]
