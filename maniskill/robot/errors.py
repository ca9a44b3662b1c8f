"""The errors of the robot model: each names what was wrong and lists the valid choices.

All derive from `maniskill.exceptions.RobotModelError`, so the CLI reports them as
bad input (exit code 1).
"""

from collections.abc import Iterable

from maniskill.exceptions import FileFieldError, RobotModelError


def _choices(known: Iterable[str], limit: int = 12) -> str:
    names = sorted(known)
    shown = ", ".join(names[:limit])
    return shown + (f", … ({len(names) - limit} more)" if len(names) > limit else "")


class RobotFileError(FileFieldError, RobotModelError):
    """A robot data file (facts.yaml, robot.yaml) that is missing, malformed or inconsistent.

    Keeps the file, the dotted field path ("" for the whole file) and the problem.
    """


class UnknownFrameError(RobotModelError):
    """A frame name the model does not have; keeps the name and the known frames."""

    def __init__(self, frame: str, known: Iterable[str], kind: str = "frame") -> None:
        self.frame = frame
        self.known = tuple(sorted(known))
        super().__init__(f"unknown {kind} '{frame}'; known: {_choices(self.known)}")


class UnknownJointError(RobotModelError):
    """A joint name the model does not have; keeps the name and the known joints."""

    def __init__(self, joint: str, known: Iterable[str]) -> None:
        self.joint = joint
        self.known = tuple(sorted(known))
        super().__init__(f"unknown joint '{joint}'; known: {_choices(self.known)}")


class UnknownGroupError(RobotModelError):
    """A joint group, gripper side or camera name the robot does not have."""

    def __init__(self, name: str, known: Iterable[str], kind: str = "joint group") -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown {kind} '{name}'; known: {_choices(self.known)}")


class ConfigurationError(RobotModelError):
    """A joint configuration of the wrong length or with values that are not finite."""

    def __init__(self, problem: str, joint_names: Iterable[str]) -> None:
        self.problem = problem
        self.joint_names = tuple(joint_names)
        super().__init__(f"{problem}; the model's {len(self.joint_names)} joints, in order: "
                         + ", ".join(self.joint_names))


class TrajectoryError(RobotModelError):
    """A joint trajectory that cannot be followed (bad shapes, times, values or joints);
    keeps the problem and the trajectory's joint names."""

    def __init__(self, problem: str, joint_names: Iterable[str]) -> None:
        self.problem = problem
        self.joint_names = tuple(joint_names)
        super().__init__(f"joint trajectory over {', '.join(self.joint_names) or 'no joints'}: "
                         f"{problem}")
