"""The control loop: setpoints at robot.yaml's control rate, physics at the model timestep.

Each control step samples the trajectory being followed (if any) at the current time,
writes the setpoints through the `JointController`, and advances MuJoCo by
`control.steps_per_control` physics steps, holding the setpoints (as the robot's joint
drivers do between two commands). The joint servos themselves act at every physics step.
"""

import math
from collections.abc import Callable

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]

from maniskill.robot.errors import RobotFileError
from maniskill.robot.joint_trajectory import JointTrajectory
from maniskill.sim.joint_controller import JointController

Observer = Callable[["ControlLoop"], None]


class ControlLoop:
    """Steps a `JointController`'s robot. Not frozen: it advances a live simulation.

    Raises (constructor):
        RobotFileError: the model's timestep is not robot.yaml's `control.timestep`.
    """

    def __init__(self, controller: JointController) -> None:
        self.controller = controller
        control = controller.spec.control
        model = controller.robot.model
        if not math.isclose(float(model.opt.timestep), control.timestep, rel_tol=1e-9):
            raise RobotFileError(controller.spec.mjcf_path, "option.timestep",
                                 f"{float(model.opt.timestep):g} s is not robot.yaml's "
                                 f"control.timestep {control.timestep:g} s")
        self.steps_per_control = control.steps_per_control
        self.period = control.period
        self._trajectory: JointTrajectory | None = None
        self._offset = 0.0

    @property
    def time(self) -> float:
        """The simulation time [s]."""
        return float(self.controller.robot.data.time)

    @property
    def trajectory(self) -> JointTrajectory | None:
        """The trajectory being followed, if any (its joints hold its end once it is over)."""
        return self._trajectory

    def follow(self, trajectory: JointTrajectory | None) -> None:
        """Starts following `trajectory` now: its first sample's time is the current
        simulation time. None stops following (the setpoints stay as they are)."""
        self._trajectory = trajectory
        if trajectory is not None:
            self._offset = self.time - trajectory.start

    def trajectory_time(self) -> float:
        """The followed trajectory's own time [s] now (0 when none is followed)."""
        return self.time - self._offset if self._trajectory is not None else 0.0

    def step(self) -> None:
        """One control period: setpoints from the followed trajectory, then the physics.

        Raises:
            UnknownJointError: the followed trajectory has a joint that is not servoed.
        """
        if self._trajectory is not None:
            self.controller.apply(self._trajectory, self.trajectory_time())
        robot = self.controller.robot
        mujoco.mj_step(robot.model, robot.data, nstep=self.steps_per_control)

    def run(self, duration: float, observer: Observer | None = None) -> int:
        """Runs control steps for `duration` [s] (rounded up to whole periods), calling
        `observer(loop)` after each; returns the number of control steps run.

        Raises:
            UnknownJointError: the followed trajectory has a joint that is not servoed.
        """
        steps = max(0, math.ceil(duration / self.period - 1e-9))
        for _ in range(steps):
            self.step()
            if observer is not None:
                observer(self)
        return steps

    def execute(self, trajectory: JointTrajectory, settle: float = 0.0,
                observer: Observer | None = None) -> int:
        """Follows `trajectory` from now to its end plus `settle` [s]; returns the number of
        control steps run.

        Raises:
            UnknownJointError: the trajectory has a joint that is not servoed.
        """
        self.follow(trajectory)
        return self.run(trajectory.duration + settle, observer)
