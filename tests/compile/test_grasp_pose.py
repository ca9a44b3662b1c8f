"""A parallel-jaw grasp's tool pose from two contacts and a normal class."""

import numpy as np
import pytest

from maniskill.compile.grasp_pose import NoApproach, grasp_pose


def test_a_top_down_grasp_closes_along_the_contacts_and_points_down() -> None:
    grasp = grasp_pose(np.array([0.4, -0.02, 0.8]), np.array([0.4, 0.02, 0.8]), "upright")
    first, twin = grasp.poses
    assert grasp.contact_distance_m == pytest.approx(0.04)
    assert first.position == pytest.approx([0.4, 0.0, 0.8])
    assert first.rotation[:, 0] == pytest.approx([0.0, 0.0, -1.0])
    assert first.rotation[:, 1] == pytest.approx([0.0, 1.0, 0.0])
    assert twin.rotation[:, 1] == pytest.approx([0.0, -1.0, 0.0])


def test_side_contacts_on_the_line_from_the_shoulder_are_a_task_failure() -> None:
    # Front and back of an object straight ahead of the shoulder: no level approach is
    # perpendicular to that line.
    with pytest.raises(NoApproach) as caught:
        grasp_pose(np.array([0.38, 0.0, 0.8]), np.array([0.42, 0.005, 0.8]), "horizontal",
                   origin=np.zeros(3))
    assert caught.value.exit_code == 2
    assert str(caught.value) == ("a horizontal approach is not perpendicular to the contacts' "
                                 "line (only 0.12 of it is left after removing the closing "
                                 "axis)")


def test_a_range_approach_leans_the_middle_of_the_range_across_the_closing_axis() -> None:
    # A rim pinch closing along the line from the robot's middle, grasped by the right arm
    # from a shoulder off that line: the lean is square to the closing axis, on the
    # shoulder's side, and makes 30 deg with the vertical (the shoulder's line would
    # have lost 4 deg of it when the closing axis was taken out).
    outer, inner = np.array([0.345, -0.04, 0.88]), np.array([0.341, -0.04, 0.88])
    grasp = grasp_pose(outer, inner, "range", (25.0, 35.0), "world_z",
                       origin=np.array([0.11, -0.335, 1.0]))
    approach = grasp.poses[0].rotation[:, 0]
    assert float(np.dot(approach, grasp.poses[0].rotation[:, 1])) == pytest.approx(0.0)
    assert float(np.degrees(np.arccos(-approach[2]))) == pytest.approx(30.0)
    assert approach[:2] == pytest.approx([0.0, 0.5], abs=1e-9)


def test_a_range_approach_leans_either_way_and_fully_where_it_closes_toward_the_shoulder(
        ) -> None:
    # The closing axis points straight at the shoulder: the lean is still 30 deg, square
    # to it (it was 4 deg once the axis was taken out of the shoulder's line); the other
    # lean is its mirror across the closing axis.
    shoulder = np.array([0.10, -0.336, 1.0])
    outer = np.array([0.377, -0.481, 0.831])
    towards = (shoulder - outer)[:2] / np.linalg.norm((shoulder - outer)[:2])
    inner = outer + np.array([*(0.003 * towards), 0.0])
    one = grasp_pose(outer, inner, "range", (25.0, 35.0), "world_z", origin=shoulder)
    other = grasp_pose(outer, inner, "range", (25.0, 35.0), "world_z", origin=shoulder,
                       lean_side=-1.0)
    for grasp in (one, other):
        approach = grasp.poses[0].rotation[:, 0]
        assert float(np.degrees(np.arccos(-approach[2]))) == pytest.approx(30.0)
        assert float(np.dot(approach[:2], towards)) == pytest.approx(0.0, abs=1e-9)
    lean, mirrored = one.poses[0].rotation[:2, 0], other.poses[0].rotation[:2, 0]
    assert mirrored == pytest.approx(-lean)
