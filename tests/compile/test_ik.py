"""IK: round trips at FK targets, tolerance, limit margins, evidence on failure, determinism."""

import numpy as np
import pytest

from maniskill.compile.ik import ArmIK, IKOptions, yawed_toward
from maniskill.compile.trajectory_errors import IKFailed, IKStatus
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel
from tests.compile.trajectory_fixtures import robot


@pytest.fixture
def robot_model() -> RobotModel:
    return robot()


def _random_targets(model: RobotModel, arm: str, count: int, seed: int) -> list[Pose]:
    """Reachable targets: FK of random collision-free arm configurations within 0.8 rad of
    home (inside the operating limits)."""
    solver = ArmIK(model, arm)
    rng = np.random.default_rng(seed)
    home = model.home[solver.indices]
    low = np.maximum(solver.lower, home - 0.8)
    high = np.minimum(solver.upper, home + 0.8)
    targets = []
    while len(targets) < count:
        q = model.home.copy()
        q[solver.indices] = rng.uniform(low, high)
        if not model.self_collisions(q):
            targets.append(model.tcp_pose(q, arm))
    return targets


@pytest.mark.parametrize("arm", ["left", "right"])
def test_round_trips_at_random_reachable_targets(robot_model: RobotModel, arm: str) -> None:
    solver = ArmIK(robot_model, arm)
    tolerance = (0.003, np.radians(2.0))
    errors = []
    for target in _random_targets(robot_model, arm, 40, seed=7):
        solution = solver.solve(target, *tolerance, robot_model.home)
        reached = robot_model.tcp_pose(solution.q, arm)
        position, angle = reached.distance_to(target)
        assert position <= tolerance[0] and angle <= tolerance[1]
        assert (position, angle) == pytest.approx(
            (solution.position_error, solution.orientation_error), abs=1e-9
        )
        errors.append(position)
        assert not robot_model.self_collisions(solution.q)
        others = np.setdiff1d(np.arange(len(robot_model.joint_names)), solver.indices)
        assert np.array_equal(solution.q[others], robot_model.home[others])
    # it aims at the centre, not the edge of the tolerance
    assert float(np.median(errors)) < 2e-4


def test_solutions_keep_the_operating_margin(robot_model: RobotModel) -> None:
    solver = ArmIK(robot_model, "left")
    margin = robot_model.spec.operating_limits.position_margin
    lower, upper = robot_model.lower[solver.indices], robot_model.upper[solver.indices]
    for target in _random_targets(robot_model, "left", 20, seed=11):
        arm_q = solver.solve(target, 0.005, 0.1, robot_model.home).q[solver.indices]
        assert np.all(arm_q >= lower + margin - 1e-12)
        assert np.all(arm_q <= upper - margin + 1e-12)


def test_a_seed_outside_the_margin_is_clamped_into_it(robot_model: RobotModel) -> None:
    solver = ArmIK(robot_model, "left")
    seed = robot_model.home.copy()
    seed[solver.indices[0]] = robot_model.upper[solver.indices[0]]
    target = robot_model.tcp_pose(robot_model.home, "left")
    q = solver.solve(target, 0.005, 0.1, seed).q
    assert q[solver.indices[0]] <= robot_model.upper[solver.indices[0]] - 0.02 + 1e-12


def test_the_seed_is_used_first_for_continuity(robot_model: RobotModel) -> None:
    solver = ArmIK(robot_model, "right")
    near = robot_model.home.copy()
    near[solver.indices] += 0.05
    solution = solver.solve(robot_model.tcp_pose(near, "right"), 0.002, 0.02, robot_model.home)
    assert solution.start == 0
    assert np.max(np.abs(solution.q - near)) < 0.02


def test_unreachable_target_raises_with_evidence(robot_model: RobotModel) -> None:
    solver = ArmIK(robot_model, "left", IKOptions(restarts=3, seed=5))
    home = robot_model.tcp_pose(robot_model.home, "left")
    target = Pose("left_tcp", "base_link", [1.6, 0.2, 0.9], home.rotation)
    with pytest.raises(IKFailed) as caught:
        solver.solve(target, 0.005, 0.1, robot_model.home)
    error = caught.value
    assert error.target is target and error.seed == 5 and error.arm == "left"
    assert error.status is IKStatus.NOT_CONVERGED and error.attempts == 4
    assert error.residual[0] > 0.5
    assert str(error).startswith(
        "IK failed (not_converged) for the left arm at left_tcp "
        "(1.6000, 0.2000, 0.9000) m in base_link: best residual "
    )
    assert str(error).endswith("after 4 start(s) (seed 5)")


def test_a_colliding_target_reports_self_collision(robot_model: RobotModel) -> None:
    # The left tool-centre point inside the chest: every configuration reaching it collides.
    solver = ArmIK(robot_model, "left", IKOptions(restarts=2))
    chest = robot_model.frame_pose(robot_model.home, "torso_link3")
    home = robot_model.tcp_pose(robot_model.home, "left")
    target = Pose("left_tcp", "base_link", chest.position, home.rotation)
    with pytest.raises(IKFailed) as caught:
        solver.solve(target, 0.05, 3.0, robot_model.home)
    assert caught.value.status in (IKStatus.SELF_COLLISION, IKStatus.NOT_CONVERGED)


def test_restarts_are_deterministic_under_a_seed(robot_model: RobotModel) -> None:
    target = _random_targets(robot_model, "left", 1, seed=3)[0]
    far = robot_model.home.copy()
    first = ArmIK(robot_model, "left", IKOptions(seed=9)).solve(target, 0.003, 0.05, far)
    again = ArmIK(robot_model, "left", IKOptions(seed=9)).solve(target, 0.003, 0.05, far)
    assert np.array_equal(first.q, again.q)


def test_unknown_arm_is_refused(robot_model: RobotModel) -> None:
    with pytest.raises(ValueError, match="unknown arm 'middle'; known: left, right"):
        ArmIK(robot_model, "middle")


def _turned(pose: Pose, angle_deg: float) -> Pose:
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return Pose(pose.frame, pose.reference, pose.position, turn @ pose.rotation)


def test_a_yaw_band_turns_the_target_to_the_nearest_about_the_vertical() -> None:
    tool = Pose("tcp", "base_link", [0.4, 0.1, 0.9],
                np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))
    target = _turned(tool, 20.0)
    inside, free = yawed_toward(target, tool, np.radians(30.0))
    assert free and inside.distance_to(tool)[1] == pytest.approx(0.0, abs=1e-9)
    clipped, free = yawed_toward(target, tool, np.radians(15.0))
    assert not free and clipped.distance_to(tool)[1] == pytest.approx(np.radians(5.0))
    np.testing.assert_array_equal(clipped.position, target.position)


def test_a_target_out_of_reach_as_turned_is_reached_within_its_yaw_band(
        robot_model: RobotModel) -> None:
    # A reachable tool pose, asked for turned 40 deg about the vertical with 2 deg of
    # orientation tolerance: the band lets the arm keep a turn it reaches.
    solver = ArmIK(robot_model, "left", IKOptions(restarts=0))
    reached = _random_targets(robot_model, "left", 1, seed=3)[0]
    target = _turned(reached, 40.0)
    solution = solver.solve(target, 0.003, np.radians(2.0), robot_model.home,
                            yaw_tolerance=np.radians(45.0))
    pose = robot_model.tcp_pose(solution.q, "left")
    assert pose.distance_to(target)[0] <= 0.003
    # Within the band of the target's turn, and each tool axis tilts as the target's does
    # (a turn about the vertical leaves the axes' heights, the rotation's last row).
    assert pose.distance_to(target)[1] <= np.radians(45.0 + 2.0)
    assert pose.distance_to(target)[1] > np.radians(10.0)  # it did turn
    np.testing.assert_allclose(pose.rotation[2], target.rotation[2], atol=np.radians(2.0))
