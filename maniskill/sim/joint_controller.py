"""Sets the robot's actuators as the robot's controller does: joint setpoints and grippers.

Every arm and torso joint has two actuators in the generated MJCF (robot.yaml `control`):
`<joint>_pos`, whose setpoint is the target position [rad], and `<joint>_vel`, whose
setpoint is the target velocity [rad/s] (the feed-forward). Each finger has one position
actuator `<finger>_pos` with a capped force; a gripper is commanded by its opening [m],
turned into finger positions by robot.yaml's gripper mapping.
"""

from collections.abc import Mapping

from maniskill.robot.errors import RobotFileError, TrajectoryError, UnknownJointError
from maniskill.robot.joint_trajectory import JointTrajectory
from maniskill.robot.robot_spec import RobotSpec
from maniskill.sim.mujoco_model import MujocoRobot


class JointController:
    """Writes setpoints into `robot.data.ctrl`. Not frozen: it drives a live simulation.

    Raises (constructor):
        RobotFileError: the model lacks an actuator robot.yaml's control section implies
            (the MJCF predates it: regenerate it).
    """

    def __init__(self, robot: MujocoRobot, spec: RobotSpec) -> None:
        self.robot = robot
        self.spec = spec
        self.servo_joints = tuple(spec.control.joints)
        names = {robot.model.actuator(i).name: i for i in range(robot.model.nu)}

        def actuator(name: str) -> int:
            if name not in names:
                raise RobotFileError(spec.mjcf_path, "", f"has no actuator '{name}'; regenerate "
                                     "it with `python -m maniskill.robot.description_builder`")
            return names[name]

        self._position = {j: actuator(f"{j}_pos") for j in self.servo_joints}
        self._velocity = {j: actuator(f"{j}_vel") for j in self.servo_joints}
        self._fingers = {finger: actuator(f"{finger}_pos") for gripper in spec.grippers.values()
                         for finger in gripper.fingers}

    def set_targets(self, positions: Mapping[str, float],
                    velocities: Mapping[str, float] | None = None) -> None:
        """Sets target positions [rad or m] and velocity feed-forward [rad/s or m/s] (0 for a
        joint `velocities` leaves out) of arm and torso joints; other joints keep theirs.

        Raises:
            UnknownJointError: a name that is not a servoed (arm or torso) joint.
            TrajectoryError: a velocity for a joint without a target position.
        """
        feed = {} if velocities is None else dict(velocities)
        for name in (*positions, *feed):
            if name not in self._position:
                raise UnknownJointError(name, self.servo_joints)
        for name in feed:
            if name not in positions:
                raise TrajectoryError(f"a velocity for '{name}' without a target position",
                                      tuple(positions))
        ctrl = self.robot.data.ctrl
        for name, value in positions.items():
            ctrl[self._position[name]] = float(value)
            ctrl[self._velocity[name]] = float(feed.get(name, 0.0))

    def target(self, joint: str) -> float:
        """The current target position [rad] of an arm or torso joint.

        Raises:
            UnknownJointError: not a servoed joint.
        """
        if joint not in self._position:
            raise UnknownJointError(joint, self.servo_joints)
        return float(self.robot.data.ctrl[self._position[joint]])

    def hold(self) -> None:
        """Targets every arm and torso joint at its current position, at rest."""
        self.set_targets({name: self.robot.joint_position(name) for name in self.servo_joints})

    def apply(self, trajectory: JointTrajectory, time: float) -> None:
        """Sets the setpoints of `trajectory`'s joints to its sample at `time` [s].

        Raises:
            UnknownJointError: the trajectory has a joint that is not servoed.
        """
        positions, velocities = trajectory.sample(time)
        names = trajectory.joint_names
        self.set_targets(dict(zip(names, positions.tolist(), strict=True)),
                         dict(zip(names, velocities.tolist(), strict=True)))

    def command_gripper(self, side: str, opening: float) -> float:
        """Commands the `side` gripper to `opening` [m]; returns the opening commanded after
        clamping into the gripper's range. Closing on an object squeezes it with the
        fingers' force cap.

        Raises:
            UnknownGroupError: no such side.
        """
        gripper = self.spec.gripper(side)
        clamped = gripper.clamp_opening(opening)
        first, second = gripper.finger_positions(clamped)
        if clamped <= gripper.opening_range[0]:
            # A close aims past closed: the servo then pushes with its full force however
            # thin the object (a pencil stopped the fingers 2 mm short, at 5 N of 20).
            squeeze = self.spec.control.fingers.squeeze_m
            first, second = first - squeeze, second + squeeze
        for finger, position in zip(gripper.fingers, (first, second), strict=True):
            self.robot.data.ctrl[self._fingers[finger]] = position
        return clamped

    def gripper_opening(self, side: str) -> float:
        """The `side` gripper's measured opening [m] (from its finger joints).

        Raises:
            UnknownGroupError: no such side.
        """
        gripper = self.spec.gripper(side)
        first, second = (self.robot.joint_position(f) for f in gripper.fingers)
        return gripper.opening(first, second)

    def finger_forces(self, side: str) -> tuple[float, float]:
        """The forces [N] the `side` gripper's finger actuators apply now (after the cap).

        Raises:
            UnknownGroupError: no such side.
        """
        gripper = self.spec.gripper(side)
        force = self.robot.data.actuator_force
        first, second = (float(force[self._fingers[f]]) for f in gripper.fingers)
        return first, second

    def tracking_error(self) -> dict[str, float]:
        """Target minus measured position [rad] of every servoed joint."""
        return {name: self.target(name) - self.robot.joint_position(name)
                for name in self.servo_joints}
