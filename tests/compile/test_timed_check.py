"""The scene check covers the trajectory as executed: the curve the timing moves each segment
along (`executed_path.executed_samples`), not the straight joint-space pieces between its
waypoints, on the real R1-Lite model."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from maniskill.compile.clear_path import ensure_clear
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.executed_path import executed_samples
from maniskill.compile.grounded_program_io import load_grounded_program
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.joint_path import (
    JointPath,
    JointSegment,
    SegmentEnd,
    joint_line,
    plan_joint_path,
    tool_positions,
)
from maniskill.compile.program_compiler import ProgramCompiler
from maniskill.compile.scene_check_records import SceneCheckOptions, intended_contacts
from maniskill.compile.scene_collision import check_scene_collisions, find_scene_collision
from maniskill.compile.scene_collision_risk import risk_of
from maniskill.compile.timing import time_joint_path, timing_curve
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.compile.world_state import WorldState
from maniskill.library import SkillLibrary
from maniskill.robot.robot_model import RobotModel

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "grounded"
#: A table top that the straight legs of `corner` stay about 18 mm above (the margin is 5 mm)
#: and that their spline dips about 11 mm into: 29 mm lower.
TABLE_TOP = 0.825


def corner(model: RobotModel, step: float | None = None) -> JointPath:
    """The left arm from home: joint 1 out by 0.8 rad (stage "out"), then joint 2 back by
    0.8 rad (stage "over"), one segment; each leg one straight piece, or pieces of `step`
    [rad]."""
    joints = model.group("left_arm")
    home = model.home[[model.index(j) for j in joints]]
    out = home + np.array([0.8, 0.0, 0.0, 0.0, 0.0, 0.0])
    over = out + np.array([0.0, -0.8, 0.0, 0.0, 0.0, 0.0])
    if step is None:
        legs = [out[None, :], over[None, :]]
    else:
        legs = [joint_line(home, out, step), joint_line(out, over, step)]
    points = np.vstack([home, *legs])
    stages = ("start", *["out"] * len(legs[0]), *["over"] * len(legs[1]))
    tools = tool_positions(model, model.home, joints, points, "left")
    segment = JointSegment(points, stages, tools, None)
    return JointPath(0, "MoveTo", "left", joints, model.home, (segment,))


def at_arm(model: RobotModel, arm: np.ndarray) -> np.ndarray:
    """The full configuration at home with the left arm's joints `arm` [rad]."""
    q = model.home.copy()
    q[[model.index(j) for j in model.group("left_arm")]] = arm
    return q


def corner_plan(model: RobotModel, path: JointPath, motion: str) -> CartesianPlan:
    """The plan of `corner`'s path: its two waypoints' tool poses, stages "out" and "over"."""
    points = path.segments[0].waypoints
    poses = [model.tcp_pose(at_arm(model, point), "left") for point in points[1:]]
    waypoints = tuple(
        Waypoint(stage, pose, 0.005, 5.0, motion)
        for stage, pose in zip(("out", "over"), poses, strict=True)
    )
    return CartesianPlan(0, "MoveTo", "left", waypoints)


def table_step() -> GroundedStep:
    return GroundedStep(
        0, "MoveTo", None, {}, "sha256:" + "0" * 64, (), None, None, table_height=TABLE_TOP
    )


def test_a_spline_that_bulges_into_the_table_is_refused(model: RobotModel) -> None:
    step = table_step()
    # Along its straight pieces (finely divided, the spline follows them) the move is clear.
    assert find_scene_collision(model, corner(model, 0.01), step).collision is None
    # Through the two corners alone the timing's spline dips into the table.
    path = corner(model)
    with pytest.raises(CollisionRisk) as caught:
        check_scene_collisions(model, path, step)
    error = caught.value
    assert str(error) == (
        "collision risk in step 0: left_gripper_finger_link2 is 3.9 mm from table "
        "(margin 5.0 mm) at path sample 12 (t = 0.400 s), stage 'out'"
    )
    assert (error.link, error.obstacle, error.stage, error.exit_code) == (
        "left_gripper_finger_link2", "table", "out", 2)
    # The configuration is one the timed trajectory passes (within a control period).
    found = find_scene_collision(model, path, step).collision
    assert found is not None and found.configuration is not None and found.segment == 0
    trajectory = time_joint_path(model, path)
    gaps = np.max(np.abs(trajectory.positions - found.configuration), axis=1)
    assert float(gaps.min()) < 0.01
    assert trajectory.times[int(np.argmin(gaps))] == pytest.approx(error.time_s, abs=1e-9)
    # Deterministic: the same check finds the same sample again.
    again = find_scene_collision(model, path, step).collision
    assert again is not None and (again.sample, again.distance) == (found.sample, found.distance)


def test_on_straight_line_stages_the_compiler_refuses_it_as_any_collision(
    model: RobotModel,
) -> None:
    path = corner(model)
    with pytest.raises(CollisionRisk) as caught:
        ensure_clear(model, corner_plan(model, path, "linear"), path, table_step(), lambda p: path)
    assert (caught.value.stage, caught.value.replans, caught.value.sample) == ("out", 0, 12)
    assert "at path sample 12 (t = 0.400 s), stage 'out'" in str(caught.value)


def test_on_free_moves_the_compiler_inserts_clearance_waypoints(model: RobotModel) -> None:
    path = corner(model)
    plan = corner_plan(model, path, "free")
    replanned: list[CartesianPlan] = []

    def replan(new: CartesianPlan) -> JointPath:
        replanned.append(new)
        return plan_joint_path(model, new, model.home)

    clear_plan, clear_path = ensure_clear(model, plan, path, table_step(), replan)
    assert len(replanned) == 1
    assert [w.stage for w in clear_plan.waypoints] == [
        "out_clearance_lift", "out_clearance_over", "out", "over"]
    assert find_scene_collision(model, clear_path, table_step(), clear_plan).collision is None


def test_the_time_is_looked_for_in_the_segment_of_the_collision(model: RobotModel) -> None:
    """A path that comes back the way it went meets the same joints twice."""
    there = corner(model).segments[0]
    stop = SegmentEnd("keep", None, 0.5, "over")
    back = JointSegment(
        there.waypoints[::-1], ("over", "in", "home"), there.tool_positions[::-1], None
    )
    path = JointPath(0, "MoveTo", "left", corner(model).joint_names, model.home,
                     (replace(there, end=stop), back))
    found = find_scene_collision(model, path, table_step(), skip=frozenset({"out", "over"}))
    collision = found.collision
    assert collision is not None and collision.segment == 1 and collision.stage == "home"
    first = time_joint_path(model, replace(path, segments=path.segments[:1])).duration
    time_s = risk_of(table_step(), collision, SceneCheckOptions(), 0, model, path).time_s
    assert time_s is not None and first < time_s < time_joint_path(model, path).duration


def test_samples_follow_the_timing_curve_at_the_check_spacing(model: RobotModel) -> None:
    segment = corner(model).segments[0]
    opts = SceneCheckOptions()
    samples, toward = executed_samples(segment, opts.max_tool_step, opts.max_joint_step)
    assert toward.tolist() == sorted(toward.tolist()) and set(toward.tolist()) == {1, 2}
    points = segment.waypoints
    steps = np.diff(np.vstack([points[:1], samples]), axis=0)
    assert float(np.max(np.abs(steps))) <= opts.max_joint_step + 1e-9
    # Every waypoint is met, and every sample is on the curve.
    ends = np.flatnonzero(np.diff(np.append(toward, 0)) != 0)
    np.testing.assert_allclose(samples[ends], points[1:], atol=1e-12)
    curve = timing_curve(points)
    on_curve = curve.at(np.linspace(0.0, curve.knots[-1], 20001))
    nearest = np.min(np.max(np.abs(samples[:, None, :] - on_curve[None]), axis=2), axis=1)
    assert float(nearest.max()) < 1e-3


def test_a_repeated_waypoint_shares_its_knot(model: RobotModel) -> None:
    home = model.home[[model.index(j) for j in model.group("left_arm")]]
    moved = home + 0.1
    curve = timing_curve(np.array([home, home, moved, moved]))
    np.testing.assert_allclose(curve.knots, [0.0, 0.0, np.sqrt(6) * 0.1, np.sqrt(6) * 0.1])
    np.testing.assert_allclose(curve.at(curve.knots), [home, home, moved, moved], atol=1e-12)
    still = timing_curve(np.array([home, home]))
    assert still.spline is None and still.at(np.zeros(3)).shape == (3, 6)


def test_a_normal_program_compiles_and_its_timed_samples_are_what_was_checked(
    model: RobotModel, library: SkillLibrary
) -> None:
    steps, holding, _ = load_grounded_program(EXAMPLES / "pick_red_lego.yaml", library)
    program = ProgramCompiler(library, model).compile(
        steps, WorldState.at_start(model, None, holding, steps)
    )
    opts = SceneCheckOptions()
    for compiled in program.steps:
        path, trajectory = compiled.compiled.path, compiled.compiled.trajectory
        intended = intended_contacts(library, compiled.step)
        report = find_scene_collision(model, path, compiled.step, compiled.plan, intended=intended)
        assert report.collision is None
        checked = [path.segments[0].waypoints[:1]]
        for segment in path.segments:
            checked.append(executed_samples(segment, opts.max_tool_step, opts.max_joint_step)[0])
        line = np.vstack(checked)
        # Each timed sample lies on the checked curve: within half the check's joint spacing
        # of a checked sample, and within 5 mrad of the chords between them (they sag by
        # less where the curve turns fastest, at a corner).
        nearest = np.max(np.abs(trajectory.positions[:, None, :] - line[None]), axis=2)
        assert float(nearest.min(axis=1).max()) <= opts.max_joint_step / 2 + 1e-6
        assert _polyline_gap(line, trajectory.positions) < 5e-3, compiled.step.skill


def _polyline_gap(line: np.ndarray, points: np.ndarray) -> float:
    """The largest Euclidean distance [rad] of `points` from the polyline through `line`."""
    a, d = line[:-1], np.diff(line, axis=0)
    length = np.maximum(np.einsum("ij,ij->i", d, d), 1e-18)
    worst = 0.0
    for point in points:
        t = np.clip(((point - a) * d).sum(axis=1) / length, 0.0, 1.0)
        worst = max(worst, float(np.min(np.linalg.norm(a + t[:, None] * d - point, axis=1))))
    return worst
