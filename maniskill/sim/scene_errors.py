"""The errors of the world builder: each names the file, the field and the valid choices.

All derive from `maniskill.exceptions.SceneError`, so the CLI reports them as bad input
(exit code 1).
"""

from collections.abc import Iterable

from maniskill.exceptions import FileFieldError, SceneError
from maniskill.yaml_fields import choices


class SceneFileError(FileFieldError, SceneError):
    """A scene or object-library file that is missing, malformed or names what does not exist.

    Keeps the file, the dotted field path ("" for the whole file) and the problem.
    """


class UnknownSceneError(SceneError):
    """A scene name with no file in the scene folder; keeps the name and the known scenes."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown scene '{name}'; known: {choices(self.known)}")


class UnknownObjectError(SceneError):
    """An object or part name the library does not have; keeps the name and the known ones."""

    def __init__(self, name: str, known: Iterable[str], kind: str = "object") -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown {kind} '{name}'; known: {choices(self.known)}")


class LayoutError(SceneError):
    """No collision-free random layout was found; keeps the scene, the seed and the tries."""

    def __init__(self, scene: str, seed: int, tries: int, stuck: str) -> None:
        self.scene = scene
        self.seed = seed
        self.tries = tries
        self.stuck = stuck
        super().__init__(f"scene '{scene}', seed {seed}: no free place for '{stuck}' inside "
                         f"the reachable band after {tries} tries; remove objects or give "
                         f"fixed positions")


class SceneRenderError(SceneError):
    """An offscreen picture that could not be rendered; keeps MuJoCo's reason."""

    def __init__(self, reason: str) -> None:
        self.reason = reason
        super().__init__(f"cannot render offscreen: {reason} (set MUJOCO_GL=egl or osmesa; "
                         f"see docs/scenes.md)")


class ReachMapError(SceneError):
    """The robot's reach map is missing, malformed or measured for other robot files."""
