"""Compiled steps played on a built MuJoCo scene: the arm's samples through the joint
servos at the control rate, the gripper events at their times, parking moves as steps of
their own. After every control period the observers run (the success judge, a recorder).
"""

import time
from collections.abc import Callable

import numpy as np

from maniskill.backends.backend import (
    SHUT,
    STALL_TOLERANCE,
    TABLE_FORCE_LIMIT,
    TRACKING_TOLERANCE,
    ExecutionFailed,
    StepExecution,
    Vector,
)
from maniskill.compile.hand_links import FINGER_LINKS
from maniskill.compile.program_compiler import CompiledStep
from maniskill.perception.observation import Observation
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel
from maniskill.sim.control_loop import ControlLoop
from maniskill.sim.joint_controller import JointController
from maniskill.sim.mujoco_model import MujocoRobot
from maniskill.sim.scene_builder import TABLE_BODY, BuiltScene

#: Settling after each step's last sample [s], and how long after a close the fingers are
#: checked [s] (they close at 0.25 m/s; the compiler dwells at least 0.2 s).
SETTLE = 0.1
FINGER_CHECK = 0.2

Observer = Callable[[], None]


class MujocoBackend:
    """Drives `scene`'s robot (see the module docstring)."""

    name = "mujoco"

    def __init__(self, scene: BuiltScene, model: RobotModel) -> None:
        self.scene = scene
        self.model = model
        self.robot = MujocoRobot(scene.model, scene.data)
        self.controller = JointController(self.robot, model.spec)
        self.controller.hold()
        self.loop = ControlLoop(self.controller)
        self.observers: list[Observer] = []
        self._start = self.loop.time
        self._tips = {arm: model.spec.gripper(arm).fingertips.name for arm in ARM_SIDES}
        self._fingers = {arm: tuple(f"{arm}_{link}" for link in FINGER_LINKS)
                         for arm in ARM_SIDES}

    @property
    def time(self) -> float:
        """Simulated seconds since the backend was made."""
        return self.loop.time - self._start

    def joint_positions(self) -> Vector:
        """The measured configuration in the robot model's joint order."""
        return np.array([self.robot.joint_position(j) for j in self.model.joint_names])

    def gripper_openings(self) -> dict[str, float]:
        """Each gripper's measured opening [m]."""
        return {arm: self.controller.gripper_opening(arm) for arm in ARM_SIDES}

    def finger_efforts(self) -> dict[str, float]:
        """Each gripper's mean finger force magnitude [N]."""
        return {arm: float(np.mean(np.abs(self.controller.finger_forces(arm))))
                for arm in ARM_SIDES}

    def observe(self) -> Observation | None:
        """None: the oracle grounder samples the world itself (camera views come with the
        perception grounder)."""
        return None

    def _period(self) -> None:
        self.loop.step()
        for observer in self.observers:
            observer()

    def settle(self, seconds: float) -> None:
        """Holds the setpoints for `seconds` [s], observers running."""
        for _ in range(max(0, int(np.ceil(seconds / self.loop.period - 1e-9)))):
            self._period()

    def _fingers_stalled(self, arm: str, width: float | None) -> str | None:
        if width is None:
            return None
        opening = self.controller.gripper_opening(arm)
        if opening < SHUT:
            return (f"the {arm} fingers closed to {opening * 1000:.1f} mm: nothing between "
                    f"them (contact width {width * 1000:.1f} mm)")
        if opening - width > STALL_TOLERANCE:
            return (f"the {arm} fingers stalled at {opening * 1000:.1f} mm, "
                    f"{(opening - width) * 1000:.1f} mm wider than the contact width "
                    f"{width * 1000:.1f} mm")
        return None

    def execute(self, step: CompiledStep, contact_width: float | None) -> StepExecution:
        """Raises: ExecutionFailed: tracking error over TRACKING_TOLERANCE, fingers pressing
        on the table harder than TABLE_FORCE_LIMIT, or, in a grasp (`contact_width` given),
        fingers that close on nothing or stall wide of the contact width. Fingers closed
        with no contact width (a press's closed fingertips) close on nothing on purpose."""
        started = time.perf_counter()
        trajectory = step.compiled.trajectory
        joints = trajectory.to_joint_trajectory()
        events = sorted(trajectory.gripper_events, key=lambda e: e.time)
        checks: list[float] = []
        tips: list[Vector] = []
        worst = pressed = 0.0
        index = step.step.index
        self.loop.follow(joints)
        begun = self.loop.time
        periods = int(np.ceil((trajectory.duration + SETTLE) / self.loop.period - 1e-9))
        for _ in range(periods):
            now = self.loop.trajectory_time()
            while events and events[0].time <= now + 1e-9:
                event = events.pop(0)
                self.controller.command_gripper(event.arm, event.opening_m)
                if event.action == "close":
                    checks.append(event.time + FINGER_CHECK)
            self._period()
            now = self.loop.time - begun
            error = max(abs(self.controller.tracking_error()[j]) for j in trajectory.joint_names)
            worst = max(worst, error)
            tips.append(self.robot.frame_pose(self._tips[step.arm]).position.copy())
            if error > TRACKING_TOLERANCE:
                self._stop()
                raise ExecutionFailed(index, f"the {step.arm} arm is blocked: tracking error "
                                      f"{error:.3f} rad (tolerance {TRACKING_TOLERANCE} rad)", now)
            pressing = self.robot.contact_force(self._fingers[step.arm], (TABLE_BODY,))
            pressed = max(pressed, pressing)
            if pressing > TABLE_FORCE_LIMIT:
                self._stop()
                raise ExecutionFailed(index, f"the {step.arm} fingers press on the table with "
                                      f"{pressing:.1f} N (limit {TABLE_FORCE_LIMIT:.0f} N)", now)
            if checks and now >= checks[0]:
                checks.pop(0)
                stalled = self._fingers_stalled(step.arm, contact_width)
                if stalled is not None:
                    self._stop()
                    raise ExecutionFailed(index, stalled, now)
        return StepExecution(self.loop.time - begun, time.perf_counter() - started, worst,
                             self.gripper_openings(), self.finger_efforts(), np.array(tips),
                             pressed)

    def _stop(self) -> None:
        """Stops following: every joint holds where it is."""
        self.loop.follow(None)
        self.controller.hold()

    def close(self) -> None:
        """Nothing to release: the scene belongs to the caller."""
