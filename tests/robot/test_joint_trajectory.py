"""The JointTrajectory record: validation with exact messages, and Hermite sampling."""

import numpy as np
import pytest

from maniskill.robot import JointTrajectory, TrajectoryError

JOINTS = ("a", "b")


def _trajectory() -> JointTrajectory:
    return JointTrajectory(JOINTS, np.array([0.0, 1.0, 3.0]),
                           np.array([[0.0, 1.0], [1.0, 1.5], [2.0, 1.0]]),
                           np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]))


def test_samples_pass_through_the_knots_with_their_velocities() -> None:
    trajectory = _trajectory()
    for k, time in enumerate(trajectory.times):
        position, velocity = trajectory.sample(float(time))
        np.testing.assert_allclose(position, trajectory.positions[k], atol=1e-12)
        if 0 < k < len(trajectory.times) - 1:
            np.testing.assert_allclose(velocity, trajectory.velocities[k], atol=1e-12)
    position, velocity = trajectory.sample(2.0)
    epsilon = 1e-6
    ahead, _ = trajectory.sample(2.0 + epsilon)
    np.testing.assert_allclose(velocity, (ahead - position) / epsilon, atol=1e-5)
    assert (trajectory.start, trajectory.end, trajectory.duration) == (0.0, 3.0, 3.0)


def test_before_and_after_it_holds_its_ends_at_rest() -> None:
    trajectory = _trajectory()
    for time, index in ((-1.0, 0), (5.0, -1)):
        position, velocity = trajectory.sample(time)
        np.testing.assert_array_equal(position, trajectory.positions[index])
        np.testing.assert_array_equal(velocity, [0.0, 0.0])


def test_the_record_is_read_only() -> None:
    trajectory = _trajectory()
    with pytest.raises(ValueError, match="read-only"):
        trajectory.positions[0, 0] = 5.0


@pytest.mark.parametrize(("times", "positions", "message"), [
    ([0.0, 1.0, 1.0], [[0, 0]] * 3, "times do not increase at sample 2 (1 s then 1 s)"),
    ([0.0, 1.0], [[0, 0]] * 3, "positions has shape (3, 2), expected (2, 2)"),
    ([0.0, np.nan], [[0, 0]] * 2, "times holds values that are not finite"),
    ([], [], "a trajectory needs at least one sample"),
])
def test_bad_records_say_what_is_wrong(times: list[float], positions: list[list[float]],
                                       message: str) -> None:
    with pytest.raises(TrajectoryError) as error:
        JointTrajectory(JOINTS, np.array(times), np.array(positions, dtype=float),
                        np.zeros((len(times), 2)))
    assert str(error.value) == f"joint trajectory over a, b: {message}"
    assert error.value.joint_names == JOINTS


def test_joint_names_are_distinct() -> None:
    with pytest.raises(TrajectoryError, match="joint names must be distinct"):
        JointTrajectory(("a", "a"), np.zeros(1), np.zeros((1, 2)), np.zeros((1, 2)))
