"""The safety validator: a compiled trajectory passes; each check rejects a bad one by hand."""

import numpy as np
import pytest

from maniskill.compile.joint_path import plan_joint_path
from maniskill.compile.safety import sparse_samples, validate_trajectory
from maniskill.compile.timing import time_joint_path
from maniskill.compile.trajectory import JointLimitsUsed, Trajectory
from maniskill.compile.trajectory_compiler import compile_plan
from maniskill.compile.trajectory_errors import SafetyCheck, UnsafeTrajectory
from maniskill.robot.robot_model import RobotModel
from tests.compile.trajectory_fixtures import pick_place_plan, robot

ARM = tuple(f"left_arm_joint{i}" for i in range(1, 7))


@pytest.fixture
def robot_model() -> RobotModel:
    return robot()


def _hand_made(
    model: RobotModel,
    positions: np.ndarray,
    velocities: np.ndarray | None = None,
    accelerations: np.ndarray | None = None,
) -> Trajectory:
    count = len(positions)
    zeros = np.zeros((count, 6))
    return Trajectory(
        ARM,
        np.arange(count) * 0.004,
        positions,
        zeros if velocities is None else velocities,
        zeros if accelerations is None else accelerations,
        (),
        JointLimitsUsed((1.5,) * 6, (4.0,) * 6, 1.0, 0.97),
        0,
        "Pick",
        "left",
        250.0,
    )


def _still(model: RobotModel, count: int = 5) -> np.ndarray:
    indices = list(model.group_indices("left_arm"))
    return np.repeat(model.home[indices][None, :], count, axis=0)


def _reject(
    model: RobotModel, trajectory: Trajectory, current: np.ndarray | None = None
) -> UnsafeTrajectory:
    with pytest.raises(UnsafeTrajectory) as caught:
        validate_trajectory(model, trajectory, model.home if current is None else current)
    return caught.value


def test_a_compiled_trajectory_passes(robot_model: RobotModel) -> None:
    compiled = compile_plan(robot_model, pick_place_plan(robot_model), robot_model.home)
    report = compiled.report
    assert report.checks == tuple(SafetyCheck)
    assert report.samples == compiled.trajectory.sample_count
    assert 2 < report.collision_samples < report.samples
    assert report.collision_samples <= report.workspace_samples


def test_a_still_trajectory_passes(robot_model: RobotModel) -> None:
    report = validate_trajectory(
        robot_model, _hand_made(robot_model, _still(robot_model)), robot_model.home
    )
    assert report.samples == 5


def test_continuity_with_the_current_state(robot_model: RobotModel) -> None:
    current = robot_model.home.copy()
    current[robot_model.index("left_arm_joint3")] += 0.01
    error = _reject(robot_model, _hand_made(robot_model, _still(robot_model)), current)
    assert error.check is SafetyCheck.CONTINUITY and error.joint == "left_arm_joint3"
    assert str(error) == (
        "unsafe trajectory: continuity check failed for left_arm_joint3 at "
        "t = 0.000 s: -1.259 rad, limit -1.249 rad (the current position is "
        "-1.249, tolerance 0.001)"
    )


def test_the_first_sample_must_be_at_rest(robot_model: RobotModel) -> None:
    velocities = np.zeros((5, 6))
    velocities[0, 1] = 0.2
    error = _reject(robot_model, _hand_made(robot_model, _still(robot_model), velocities))
    assert str(error) == (
        "unsafe trajectory: continuity check failed for left_arm_joint2 at "
        "t = 0.000 s: 0.2 rad, limit 1e-06 rad (the first sample is not at "
        "rest)"
    )


def test_joint_limits(robot_model: RobotModel) -> None:
    positions = _still(robot_model)
    upper = robot_model.upper[robot_model.index("left_arm_joint4")]
    positions[3, 3] = upper + 0.05
    error = _reject(robot_model, _hand_made(robot_model, positions))
    assert (error.check, error.joint, error.time) == (
        SafetyCheck.JOINT_LIMITS,
        "left_arm_joint4",
        0.012,
    )
    assert error.value == pytest.approx(upper + 0.05) and error.limit == upper
    assert str(error).startswith(
        "unsafe trajectory: joint_limits check failed for left_arm_joint4 at t = 0.012 s: "
    )


def test_not_finite_is_a_joint_limit_failure(robot_model: RobotModel) -> None:
    positions = _still(robot_model)
    positions[2, 0] = np.nan
    error = _reject(robot_model, _hand_made(robot_model, positions))
    assert error.check is SafetyCheck.JOINT_LIMITS and error.detail == "not finite"


def test_velocity_limit(robot_model: RobotModel) -> None:
    velocities = np.zeros((5, 6))
    velocities[2, 4] = -1.6
    error = _reject(robot_model, _hand_made(robot_model, _still(robot_model), velocities))
    assert str(error) == (
        "unsafe trajectory: velocity check failed for left_arm_joint5 at "
        "t = 0.008 s: -1.6 rad/s, limit 1.5 rad/s"
    )


def test_acceleration_limit(robot_model: RobotModel) -> None:
    accelerations = np.zeros((5, 6))
    accelerations[4, 5] = 4.2
    error = _reject(robot_model, _hand_made(robot_model, _still(robot_model), None, accelerations))
    assert str(error) == (
        "unsafe trajectory: acceleration check failed for left_arm_joint6 at "
        "t = 0.016 s: 4.2 rad/s^2, limit 4 rad/s^2"
    )


def test_toppra_overshoot_would_be_caught(robot_model: RobotModel) -> None:
    # timing given the full limits (fraction 1, no retries) overshoots between grid points
    from maniskill.compile.timing import TimingOptions
    from maniskill.compile.trajectory_errors import TimingFailed

    path = plan_joint_path(robot_model, pick_place_plan(robot_model), robot_model.home)
    with pytest.raises(TimingFailed):
        time_joint_path(robot_model, path, TimingOptions(toppra_fraction=1.0, retries=0))


def test_workspace_box(robot_model: RobotModel) -> None:
    positions = _still(robot_model, 40)
    # lower the shoulder pitch gradually: the tool-centre point sinks below the table top
    positions[:, 1] += np.linspace(0.0, 0.6, 40)
    error = _reject(robot_model, _hand_made(robot_model, positions))
    assert error.check is SafetyCheck.WORKSPACE and error.joint == "left_tcp"
    assert (
        error.limit in robot_model.spec.workspace.tcp_box[0] + robot_model.spec.workspace.tcp_box[1]
    )
    assert str(error).startswith("unsafe trajectory: workspace check failed for left_tcp at t = ")
    assert str(error).endswith(f" m, limit {error.limit:.4g} m (z leaves the tcp box)")


def test_self_collision_at_a_known_pose(robot_model: RobotModel) -> None:
    # a hand-made configuration whose left forearm is inside the torso, inside the box
    rng = np.random.default_rng(0)
    indices = list(robot_model.group_indices("left_arm"))
    lower, upper = robot_model.lower[indices], robot_model.upper[indices]
    box = robot_model.spec.workspace.tcp_box
    for _ in range(5000):
        q = robot_model.home.copy()
        q[indices] = rng.uniform(lower, upper)
        tcps = [robot_model.tcp_pose(q, s).position for s in ("left", "right")]
        inside = all(np.all(p >= box[0]) and np.all(p <= box[1]) for p in tcps)
        if inside and robot_model.self_collisions(q):
            break
    else:
        pytest.fail("no colliding configuration inside the box")
    current = q.copy()
    trajectory = _hand_made(robot_model, np.repeat(q[indices][None, :], 3, axis=0))
    error = _reject(robot_model, trajectory, current)
    assert error.check is SafetyCheck.SELF_COLLISION
    a, b = error.joint.split("/")
    assert (a, b) in robot_model.self_collisions(q)
    assert str(error) == (
        f"unsafe trajectory: self_collision check failed for {a}/{b} at "
        f"t = 0.000 s: 0 m, limit 0 m "
        f"({len(robot_model.self_collisions(q))} link pair(s) touch)"
    )


def test_sparse_samples_keep_the_ends_and_the_step() -> None:
    positions = np.linspace(0.0, 1.0, 101)[:, None] * np.ones((1, 6))
    picked = sparse_samples(positions, 0.05)
    assert picked[0] == 0 and picked[-1] == 100
    assert np.max(np.diff(positions[picked, 0])) <= 0.05 + 1e-12


def test_unsafe_trajectory_is_a_task_failure() -> None:
    error = UnsafeTrajectory(SafetyCheck.VELOCITY, "j", 0.0, 2.0, 1.5)
    assert error.exit_code == 2
