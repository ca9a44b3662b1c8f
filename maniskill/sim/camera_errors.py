"""The errors of the camera rig: each names the setting or camera and the valid choices.

All derive from `maniskill.exceptions.SceneError`, so the CLI reports them as bad input
(exit code 1).
"""

from collections.abc import Iterable

from maniskill.exceptions import SceneError


class UnknownCameraError(SceneError):
    """A camera name the robot does not have; keeps the name and the known cameras."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown camera '{name}'; known: {', '.join(self.known)}")


class CaptureSettingError(SceneError):
    """A capture or noise setting out of its range; keeps the setting, its value and the
    valid range."""

    def __init__(self, setting: str, value: float, valid: str) -> None:
        self.setting = setting
        self.value = value
        self.valid = valid
        super().__init__(f"{setting} = {value:g} is out of range; valid: {valid}")
