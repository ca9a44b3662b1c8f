"""Joint path: linear stages every 1 cm and straight, segments split at gripper events."""

from dataclasses import replace

import numpy as np
import pytest

from maniskill.compile.ik import ArmIK
from maniskill.compile.joint_path import JointPath, plan_joint_path
from maniskill.compile.tool_line import follow_line, tool_line
from maniskill.compile.trajectory_errors import IKFailed, IKStatus, JointPathError
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.robot.robot_model import RobotModel
from tests.compile.trajectory_fixtures import offset_pose, pick_place_plan, robot


@pytest.fixture
def robot_model() -> RobotModel:
    return robot()


@pytest.fixture
def path(robot_model: RobotModel) -> JointPath:
    return plan_joint_path(robot_model, pick_place_plan(robot_model), robot_model.home)


def test_segments_split_at_gripper_events(path: JointPath) -> None:
    assert len(path.segments) == 2
    first, second = path.segments
    assert first.end is not None and first.end.action == "close"
    assert first.end.opening_m == 0.03 and first.end.dwell_s == 0.3
    assert second.end is not None and second.end.action == "open"
    assert second.end.dwell_s == 0.2  # the shortest dwell at a gripper event
    assert np.array_equal(first.waypoints[-1], second.waypoints[0])
    assert path.joint_names == tuple(f"left_arm_joint{i}" for i in range(1, 7))
    assert np.array_equal(path.end, second.waypoints[-1])


def test_linear_stages_are_sampled_every_centimetre_and_straight(
    robot_model: RobotModel, path: JointPath
) -> None:
    plan = pick_place_plan(robot_model)
    for segment in path.segments:
        for stage in ("approach", "lift"):
            picked = [k for k, s in enumerate(segment.stages) if s == stage and k > 0]
            if not picked:
                continue
            # the stage's line runs from the previous waypoint to its goal
            tools = segment.tool_positions[[picked[0] - 1, *picked]]
            steps = np.linalg.norm(np.diff(tools, axis=0), axis=1)
            assert steps.max() <= 0.01 + 0.006  # 1 cm, plus the IK tolerance either end
            goal = next(w for w in plan.waypoints if w.stage == stage).pose.position
            start = tools[0]
            direction = (goal - start) / np.linalg.norm(goal - start)
            offsets = tools - start
            off_line = np.linalg.norm(offsets - np.outer(offsets @ direction, direction), axis=1)
            assert off_line.max() <= 0.003
            assert len(picked) >= int(np.linalg.norm(goal - start) / 0.01)


def test_free_stages_move_in_small_joint_steps(path: JointPath) -> None:
    for segment in path.segments:
        assert np.abs(np.diff(segment.waypoints, axis=0)).max() <= 0.25


def test_waypoints_are_reached_within_tolerance(robot_model: RobotModel, path: JointPath) -> None:
    plan = pick_place_plan(robot_model)
    q = robot_model.home.copy()
    indices = list(robot_model.group_indices("left_arm"))
    for waypoint, segment, k in (
        (plan.waypoints[1], path.segments[0], -1),
        (plan.waypoints[3], path.segments[1], -1),
    ):
        q[indices] = segment.waypoints[k]
        distance, angle = robot_model.tcp_pose(q, "left").distance_to(waypoint.pose)
        assert distance <= waypoint.position_tolerance_m
        assert np.degrees(angle) <= waypoint.orientation_tolerance_deg


def test_deterministic(robot_model: RobotModel, path: JointPath) -> None:
    again = plan_joint_path(robot_model, pick_place_plan(robot_model), robot_model.home)
    for a, b in zip(path.segments, again.segments, strict=True):
        assert np.array_equal(a.waypoints, b.waypoints)


def test_empty_plan_is_refused(robot_model: RobotModel) -> None:
    with pytest.raises(JointPathError, match=r"^step 4: Pick has no waypoints \(an empty path\)$"):
        plan_joint_path(robot_model, CartesianPlan(4, "Pick", "left", ()), robot_model.home)


def test_bad_waypoints_are_refused(robot_model: RobotModel) -> None:
    pose = offset_pose(robot_model, "left", 0, 0, 0)
    cases = [
        (
            CartesianPlan(1, "Pick", "middle", (Waypoint("a", pose, 0.01, 5, "free"),)),
            "step 1: unknown arm 'middle'; known: left, right",
        ),
        (
            CartesianPlan(1, "Pick", "left", (Waypoint("a", pose, 0.01, 5, "jump"),)),
            "step 1: stage 'a': unknown motion 'jump'; known: linear, free",
        ),
        (
            CartesianPlan(1, "Pick", "left", (Waypoint("a", pose, 0.0, 5, "free"),)),
            "step 1: stage 'a': tolerances must be positive, got 0.0 m and 5 deg",
        ),
        (
            CartesianPlan(1, "Pick", "left", (Waypoint("a", pose, 0.01, 5, "free", "close"),)),
            "step 1: stage 'a': gripper close without an opening",
        ),
    ]
    for plan, message in cases:
        with pytest.raises(JointPathError) as caught:
            plan_joint_path(robot_model, plan, robot_model.home)
        assert str(caught.value) == message


def test_an_unreachable_linear_stage_raises_ik_failed(robot_model: RobotModel) -> None:
    far = offset_pose(robot_model, "left", 0.9, 0.0, 0.0)
    plan = CartesianPlan(2, "Push", "left", (Waypoint("push", far, 0.005, 5, "linear"),))
    with pytest.raises(IKFailed) as caught:
        plan_joint_path(robot_model, plan, robot_model.home)
    assert caught.value.arm == "left" and caught.value.attempts == 1


def test_a_line_with_a_least_pose_ends_where_the_arms_reach_does(robot_model: RobotModel
                                                                ) -> None:
    # Straight out 0.9 m: out of reach past some point; the least pose 3 cm out is not.
    far = offset_pose(robot_model, "left", 0.9, 0.0, 0.0)
    least = offset_pose(robot_model, "left", 0.03, 0.0, 0.0)
    out = Waypoint("withdraw", far, 0.005, 5, "linear", least_pose=least)
    path = plan_joint_path(robot_model, CartesianPlan(2, "Release", "left", (out,)),
                           robot_model.home)
    reached = path.segments[-1].tool_positions[-1]
    start = robot_model.tcp_pose(robot_model.home, "left").position
    travelled = float(reached[0] - start[0])
    assert 0.03 <= travelled < 0.9
    np.testing.assert_allclose(reached[1:], start[1:], atol=0.005)  # along the line
    with pytest.raises(IKFailed):  # the same line without it fails, as before
        plan_joint_path(robot_model, CartesianPlan(2, "Release", "left", (replace(
            out, least_pose=None),)), robot_model.home)


def test_a_least_pose_out_of_reach_fails_the_line(robot_model: RobotModel) -> None:
    far = offset_pose(robot_model, "left", 0.9, 0.0, 0.0)
    out = Waypoint("withdraw", far, 0.005, 5, "linear", least_pose=far)
    with pytest.raises(IKFailed) as caught:
        plan_joint_path(robot_model, CartesianPlan(2, "Release", "left", (out,)),
                        robot_model.home)
    assert caught.value.arm == "left"


def test_a_line_the_free_moves_branch_cannot_follow_is_traced_back_from_its_end(
    robot_model: RobotModel,
) -> None:
    # Followed forward from where the free move's IK puts the arm, the 20 cm line jumps a
    # joint by more than 0.25 rad, even with every pose refined; solved at its far end and
    # followed back, it does not.
    entry = Waypoint("entry", offset_pose(robot_model, "left", 0.0, 0.17, -0.13), 0.005, 5.0,
                     "free")
    goal = Waypoint("push", offset_pose(robot_model, "left", 0.18, 0.08, -0.12), 0.005, 5.0,
                    "linear")
    solver = ArmIK(robot_model, "left")
    entered = solver.solve(entry.pose, 0.005, np.radians(5.0), robot_model.home)
    line = tool_line(robot_model.frame_pose(entered.q, solver.frame), goal.pose, 0.01, 0.05)
    with pytest.raises(IKFailed) as caught:
        follow_line(solver, line[1:], goal, entered.q, 0.25)
    assert caught.value.status is IKStatus.DISCONTINUOUS
    path = plan_joint_path(robot_model, CartesianPlan(1, "Push", "left", (entry, goal)),
                           robot_model.home)
    (segment,) = path.segments
    pushed = [k for k, stage in enumerate(segment.stages) if stage == "push"]
    assert len(pushed) >= 20  # every centimetre of the line
    steps = np.abs(np.diff(segment.waypoints[[pushed[0] - 1, *pushed]], axis=0))
    assert steps.max() <= 0.25
    tools = segment.tool_positions[pushed]
    assert np.linalg.norm(tools[-1] - goal.pose.position) <= goal.position_tolerance_m
