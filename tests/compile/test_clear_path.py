"""Clear paths: clearance waypoints first, then free moves planned around obstacles
(RRT-Connect), on the real R1-Lite model."""

import numpy as np
import pytest

from maniskill.compile.clear_path import ensure_clear, reroute
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.joint_path import JointPath, plan_joint_path
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.compile.scene_collision import check_scene_collisions, find_scene_collision
from maniskill.compile.waypoint import CartesianPlan
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder
from tests.compile.test_scene_collision import bare_step, low_moves, post


def test_ensure_clear_inserts_a_clearance_waypoint_and_the_new_path_is_clear(
    model: RobotModel,
) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    step = bare_step((post(),))
    replanned: list[CartesianPlan] = []

    def replan(new: CartesianPlan) -> JointPath:
        replanned.append(new)
        return plan_joint_path(model, new, model.home)

    clear_plan, clear_path = ensure_clear(model, plan, path, step, replan)
    assert 1 <= len(replanned) <= SceneCheckOptions().max_replans
    stages = [w.stage for w in clear_plan.waypoints]
    assert any(s.endswith("_clearance_over") for s in stages)
    assert stages[-1] == "b" and "a" in stages
    top = post().top + SceneCheckOptions().inflation
    over = [w for w in clear_plan.waypoints if w.stage.endswith("_clearance_over")]
    assert all(w.pose.position[2] >= top + SceneCheckOptions().clearance - 1e-9 for w in over)
    assert check_scene_collisions(model, clear_path, step, clear_plan).collision is None
    # The goals are kept.
    np.testing.assert_allclose(clear_plan.waypoints[-1].pose.position, [0.36, 0.02, 0.82])


def test_ensure_clear_gives_up_with_a_collision_risk(model: RobotModel) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    with pytest.raises(CollisionRisk) as caught:
        ensure_clear(
            model,
            plan,
            path,
            bare_step((post(),)),
            lambda p: plan_joint_path(model, p, model.home),
            SceneCheckOptions(max_replans=0, reroutes=0),
        )
    assert caught.value.obstacle == "post" and caught.value.replans == 0


def test_a_free_move_is_planned_around_the_obstacle_when_clearance_is_not_allowed(
    model: RobotModel,
) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    step = bare_step((post(),))
    options = SceneCheckOptions(max_replans=0)
    clear_plan, clear_path = ensure_clear(
        model, plan, path, step, lambda p: plan_joint_path(model, p, model.home), options
    )
    assert clear_plan is plan  # no waypoint added: the joint path goes around
    assert find_scene_collision(model, clear_path, step, plan, options).collision is None
    before = np.vstack([s.waypoints for s in path.segments])
    after = np.vstack([s.waypoints for s in clear_path.segments])
    np.testing.assert_allclose(after[0], before[0])
    np.testing.assert_allclose(after[-1], before[-1])
    assert len(after) != len(before) or not np.allclose(after, before)
    steps = np.abs(np.diff(after, axis=0)).max(axis=1)
    assert steps.max() <= 0.1 + 1e-9  # densified like any free move
    for q in after:
        assert model.self_collisions(dict(zip(path.joint_names, q, strict=True))) == ()


def test_rerouting_the_same_collision_twice_gives_the_same_path(model: RobotModel) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    step = bare_step((post(),))
    found = find_scene_collision(model, path, step, plan).collision
    assert found is not None
    a, b = (reroute(model, path, step, plan, found) for _ in range(2))
    assert a is not None and b is not None
    for x, y in zip(a.segments, b.segments, strict=True):
        np.testing.assert_array_equal(x.waypoints, y.waypoints)


def test_no_reroute_when_the_goal_itself_collides(model: RobotModel) -> None:
    plan = low_moves(model)
    path = plan_joint_path(model, plan, model.home)
    # A post right where the first move ends: no path can end there.
    blocking = bare_step((cylinder("post", 0.36, 0.30, 0.03, 0.14),))
    found = find_scene_collision(model, path, blocking, plan).collision
    assert found is not None
    assert reroute(model, path, blocking, plan, found) is None
