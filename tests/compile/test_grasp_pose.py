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
