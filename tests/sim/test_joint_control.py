"""Joint control as on the robot: step response and trajectory tracking in MuJoCo.

Run with `-s` to see the measured figures (docs/robot.md quotes them).
"""

from dataclasses import dataclass

import numpy as np
import pytest

from maniskill.robot import (
    RobotModel,
    RobotSpec,
    TrajectoryError,
    UnknownJointError,
    load_robot_spec,
)
from maniskill.sim import ControlLoop, JointController, MujocoRobot
from tests.sim.motion_helpers import quintic, quintic_duration

STEP = 0.3  # [rad]
BAND = 0.02  # settling band, fraction of the step


@pytest.fixture(scope="module")
def spec() -> RobotSpec:
    return load_robot_spec()


def _loop(spec: RobotSpec) -> tuple[MujocoRobot, JointController, ControlLoop]:
    robot = MujocoRobot.load()
    controller = JointController(robot, spec)
    return robot, controller, ControlLoop(controller)


@dataclass(frozen=True)
class StepResponse:
    """A step's settling time [s] (last exit from the band) and overshoot (fraction)."""

    settling_time: float
    overshoot: float
    final_error: float


def _step_response(spec: RobotSpec, model: RobotModel, joint: str) -> StepResponse:
    robot, controller, loop = _loop(spec)
    loop.run(0.1)
    start = robot.joint_position(joint)
    upper = model.operating_position_limits(joint)[1]
    step = STEP if start + STEP < upper else -STEP
    target = start + step
    controller.set_targets({joint: target})
    began = loop.time
    times, values = [], []
    loop.run(1.0, lambda lp: (times.append(lp.time - began),
                              values.append(robot.joint_position(joint))))
    error = (np.array(values) - target) / step  # signed: > 0 is past the target
    outside = np.flatnonzero(np.abs(error) > BAND)
    settling = 0.0 if outside.size == 0 else times[int(outside[-1])]
    return StepResponse(settling, max(0.0, float(error.max())), float(error[-1]))


@pytest.mark.parametrize("joint", ["torso_joint1", "torso_joint2", "torso_joint3",
                                   "left_arm_joint1", "left_arm_joint2", "left_arm_joint3",
                                   "left_arm_joint4", "left_arm_joint6", "right_arm_joint2",
                                   "right_arm_joint5"])
def test_a_step_settles_fast_without_overshoot(spec: RobotSpec, robot_model: RobotModel,
                                               joint: str) -> None:
    response = _step_response(spec, robot_model, joint)
    print(f"\nstep {STEP} rad on {joint}: into ±{BAND:.0%} after {response.settling_time:.3f} s, "
          f"overshoot {response.overshoot:.2%}, final error {response.final_error:+.3%}")
    assert response.settling_time < 0.5
    assert response.overshoot < 0.05
    assert abs(response.final_error) < BAND


def test_a_timed_trajectory_is_tracked_at_the_tool_centre(spec: RobotSpec,
                                                          robot_model: RobotModel) -> None:
    """Torso and both arms at once, a quintic at the operating limits: the tool-centre points
    (MuJoCo) follow the commanded configuration's (Pinocchio FK) within 1 cm while moving and
    3 mm once settled."""
    joints = (*spec.group("torso"), *spec.group("left_arm"), *spec.group("right_arm"))
    start = np.array([spec.home[j] for j in joints])
    delta = np.array([-0.10, 0.15, -0.10,
                      0.5, -0.4, 0.5, -0.5, 0.5, 0.6,
                      -0.5, -0.4, 0.5, -0.5, -0.5, -0.6])
    goal = start + delta
    assert robot_model.self_collisions(dict(zip(joints, goal, strict=True))) == ()
    duration = quintic_duration(robot_model, joints, start, goal)
    trajectory = quintic(joints, start, goal, duration)
    robot, _controller, loop = _loop(spec)
    loop.run(0.1)
    samples: list[tuple[float, float]] = []

    def measure(lp: ControlLoop) -> None:
        commanded, _ = trajectory.sample(lp.trajectory_time())
        q = robot_model.configuration(dict(zip(joints, commanded, strict=True)))
        error = max(float(np.linalg.norm(robot_model.tcp_pose(q, side).position
                                         - robot.frame_pose(f"{side}_tcp").position))
                    for side in ("left", "right"))
        samples.append((lp.trajectory_time(), error))

    loop.execute(trajectory, settle=1.0, observer=measure)
    times, errors = np.array(samples).T
    moving = errors[times <= duration].max()
    settled = errors[times >= duration + 0.5].max()
    print(f"\ntracking a {duration:.2f} s quintic (torso and both arms): tool-centre error "
          f"{moving * 1e3:.2f} mm max while moving, {settled * 1e3:.3f} mm max from 0.5 s "
          "after the end")
    assert moving < 0.01
    assert settled < 0.003


def test_the_gripper_goes_to_the_commanded_opening(spec: RobotSpec) -> None:
    robot, controller, loop = _loop(spec)
    assert controller.command_gripper("left", 0.03) == 0.03
    assert controller.command_gripper("right", 0.5) == pytest.approx(0.10)
    openings = []
    loop.run(0.6, lambda lp: openings.append(controller.gripper_opening("left")))
    assert controller.gripper_opening("left") == pytest.approx(0.03, abs=1e-4)
    assert controller.gripper_opening("right") == pytest.approx(0.10, abs=1e-4)
    first, second = (robot.joint_position(f) for f in spec.gripper("left").fingers)
    assert first == pytest.approx(-second, abs=1e-5)
    speed = np.abs(np.diff(openings)).max() / loop.period / 2.0  # each finger
    assert speed <= 0.25 * 1.05  # the finger motor's speed


def test_setpoints_hold_the_robot_where_it_is(spec: RobotSpec) -> None:
    """Gravity compensation and the home setpoints of the keyframe: the robot stays put."""
    robot, controller, loop = _loop(spec)
    loop.run(1.0)
    drift = max(abs(error) for error in controller.tracking_error().values())
    assert drift < 1e-4
    controller.hold()
    assert controller.target("left_arm_joint2") == robot.joint_position("left_arm_joint2")


def test_only_servoed_joints_take_setpoints(spec: RobotSpec) -> None:
    controller = _loop(spec)[1]
    with pytest.raises(UnknownJointError, match="unknown joint 'left_gripper_finger_joint1'; "
                                                "known: left_arm_joint1"):
        controller.set_targets({"left_gripper_finger_joint1": 0.01})
    with pytest.raises(TrajectoryError) as error:
        controller.set_targets({"left_arm_joint1": 0.0}, {"torso_joint1": 0.1})
    assert str(error.value) == ("joint trajectory over left_arm_joint1: a velocity for "
                                "'torso_joint1' without a target position")
