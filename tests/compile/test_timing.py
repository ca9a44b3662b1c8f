"""Timing: limits respected on the samples, rest to rest, control rate, events with dwell."""

import numpy as np
import pytest

from maniskill.compile.joint_path import JointPath, plan_joint_path
from maniskill.compile.timing import (
    TimingOptions,
    constant_velocity_timing,
    time_joint_path,
    time_segment,
)
from maniskill.compile.trajectory import Trajectory
from maniskill.compile.trajectory_errors import TimingFailed, TimingStatus
from maniskill.robot.joint_trajectory import JointTrajectory
from tests.compile.trajectory_fixtures import pick_place_plan, robot


@pytest.fixture(scope="module")
def path() -> JointPath:
    model = robot()
    return plan_joint_path(model, pick_place_plan(model), model.home)


@pytest.fixture(scope="module")
def trajectory(path: JointPath) -> Trajectory:
    return time_joint_path(robot(), path, artifact_hashes={"filled_skill": "sha256:ab"})


def test_samples_respect_the_operating_limits(trajectory: Trajectory) -> None:
    assert np.all(np.abs(trajectory.velocities) <= 1.5 + 1e-9)
    assert np.all(np.abs(trajectory.accelerations) <= 4.0 + 1e-9)
    assert trajectory.limits.velocity == (1.5,) * 6
    assert trajectory.limits.acceleration == (4.0,) * 6
    assert trajectory.limits.toppra_fraction <= 0.97
    # time-optimal: some joint comes close to a limit
    assert np.abs(trajectory.accelerations).max() > 0.8 * 4.0


def test_speed_scale_slows_it_down(path: JointPath, trajectory: Trajectory) -> None:
    slow = time_joint_path(robot(), path, TimingOptions(speed_scale=0.5))
    assert np.all(np.abs(slow.velocities) <= 0.75 + 1e-9)
    assert np.all(np.abs(slow.accelerations) <= 2.0 + 1e-9)
    assert slow.duration > 1.3 * (trajectory.duration - 0.5)
    with pytest.raises(ValueError, match=r"speed scale must be in \(0, 1\], got 1.5"):
        time_joint_path(robot(), path, TimingOptions(speed_scale=1.5))


def test_sampled_at_the_control_rate_from_zero(trajectory: Trajectory) -> None:
    assert trajectory.control_rate == 250.0
    assert trajectory.times[0] == 0.0
    assert np.allclose(np.diff(trajectory.times), 0.004, atol=1e-12)


def test_segments_start_and_end_at_rest_with_gripper_events_and_dwell(
    path: JointPath, trajectory: Trajectory
) -> None:
    assert np.array_equal(trajectory.positions[0], path.segments[0].waypoints[0])
    assert np.all(trajectory.velocities[0] == 0.0)
    assert np.all(trajectory.velocities[-1] == 0.0)
    assert np.array_equal(trajectory.positions[-1], path.end)
    close, release = trajectory.gripper_events
    assert (close.arm, close.action, close.opening_m) == ("left", "close", 0.03)
    assert (release.action, release.opening_m) == ("open", 0.08)
    for event, dwell in ((close, 0.3), (release, 0.2)):
        k = int(np.argmin(np.abs(trajectory.times - event.time)))
        assert trajectory.times[k] == pytest.approx(event.time, abs=1e-9)
        held = (trajectory.times >= event.time - 1e-9) & (
            trajectory.times <= event.time + dwell + 1e-9
        )
        assert np.all(trajectory.velocities[held] == 0.0)
        assert np.ptp(trajectory.positions[held], axis=0).max() == 0.0
        assert np.array_equal(
            trajectory.positions[k], path.segments[0 if event is close else 1].waypoints[-1]
        )
    assert trajectory.duration == pytest.approx(release.time + 0.2, abs=1e-9)


def test_positions_integrate_the_velocities(trajectory: Trajectory) -> None:
    dt = np.diff(trajectory.times)[:, None]
    mean_velocity = (trajectory.velocities[1:] + trajectory.velocities[:-1]) / 2
    assert np.allclose(np.diff(trajectory.positions, axis=0), mean_velocity * dt, atol=2e-4)


def test_to_joint_trajectory(trajectory: Trajectory) -> None:
    followed = trajectory.to_joint_trajectory()
    assert isinstance(followed, JointTrajectory)
    assert followed.joint_names == trajectory.joint_names
    assert followed.duration == trajectory.duration
    assert trajectory.artifact_hashes == {"filled_skill": "sha256:ab"}
    assert not trajectory.positions.flags.writeable


def test_deterministic(path: JointPath, trajectory: Trajectory) -> None:
    again = time_joint_path(robot(), path, artifact_hashes={"filled_skill": "sha256:ab"})
    assert np.array_equal(again.positions, trajectory.positions)
    assert np.array_equal(again.accelerations, trajectory.accelerations)


def test_constant_velocity_reference_is_slower(path: JointPath, trajectory: Trajectory) -> None:
    reference = constant_velocity_timing(robot(), path)
    assert len(reference.segment_durations) == 2
    assert reference.dwell == pytest.approx(0.5)
    assert reference.duration > trajectory.duration


def test_a_single_waypoint_is_a_single_sample() -> None:
    timed = time_segment(np.zeros((3, 6)), np.ones(6), np.ones(6), 250.0, TimingOptions())
    assert timed.times.tolist() == [0.0]


def test_limits_that_cannot_be_met_raise_timing_failed() -> None:
    waypoints = np.array([[0.0] * 6, [0.3] + [0.0] * 5, [0.3, 0.3] + [0.0] * 4])
    with pytest.raises(TimingFailed) as caught:
        time_segment(
            waypoints, np.ones(6), np.ones(6), 250.0, TimingOptions(toppra_fraction=1.5, retries=0)
        )
    assert caught.value.status is TimingStatus.LIMITS_EXCEEDED
    assert str(caught.value).startswith("timing failed (limits_exceeded) on segment 0: ")


def test_the_sampled_profile_is_toppras_constant_acceleration_parametrisation() -> None:
    # The timing samples toppra's path speeds itself (vectorised); it must agree exactly
    # with toppra's own ParametrizeConstAccel.
    import toppra
    from toppra.interpolator import propose_gridpoints

    from maniskill.compile.timing import _ConstantAccelerationProfile, _constraints, _spline

    rng = np.random.default_rng(0)
    points = np.cumsum(rng.uniform(-0.05, 0.05, size=(40, 6)), axis=0)
    path, _ = _spline(points)
    grid = propose_gridpoints(path, max_err_threshold=1e-3, min_nb_points=100)
    algorithm = toppra.algorithm.TOPPRA(
        _constraints(0.97, (1.5,) * 6, (4.0,) * 6),
        path,
        gridpoints=grid,
        parametrizer="ParametrizeConstAccel",
    )
    reference = algorithm.compute_trajectory(0.0, 0.0)
    _, speeds, _ = algorithm.compute_parameterization(0.0, 0.0)
    profile = _ConstantAccelerationProfile(grid, np.maximum(speeds, 0.0))
    assert profile.duration == pytest.approx(reference.duration, abs=1e-12)
    tau = np.linspace(0.0, reference.duration, 501)
    for order, samples in enumerate(profile.sample(path, tau)):
        np.testing.assert_allclose(samples, reference(tau, order), atol=1e-12)
