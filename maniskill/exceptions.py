"""The root of every error msf raises on purpose, and one subclass per stage.

Each subclass builds its own message from the evidence it keeps, so a caller
can both print it and inspect it. Only the CLI turns these into exit codes.
"""

from pathlib import Path


class ManiskillError(Exception):
    """Anything msf reports as bad input or a failed step (never a bug)."""

    #: The process exit code the CLI uses: 1 bad input, 2 the robot task failed.
    exit_code: int = 1


class FileFieldError(ManiskillError):
    """A data file with bad input at a dotted field ("" for the whole file).

    Keeps the file, the field and the problem. Each stage's file errors derive from it
    and from their stage's root (see `maniskill.yaml_fields`).
    """

    def __init__(self, path: Path, field: str, problem: str) -> None:
        self.path = path
        self.field = field
        self.problem = problem
        where = f"{path}: field '{field}'" if field else str(path)
        super().__init__(f"{where}: {problem}")


class DslError(ManiskillError):
    """A skill, contract or class-table source that cannot be used."""


class RobotModelError(ManiskillError):
    """A robot description that cannot be loaded or does not agree with itself."""


class PlanError(ManiskillError):
    """An instruction the planner cannot turn into skill calls."""


class FillError(ManiskillError):
    """A skill-object pair that could not be filled into a valid artifact."""


class ArtifactError(ManiskillError):
    """An artifact file that is missing, unreadable or does not match its schema."""


class SceneError(ManiskillError):
    """A scene file, object library entry or layout that cannot be built into a world."""


class SuiteError(ManiskillError):
    """A suite file that cannot be read or names what does not exist."""


class CompileError(ManiskillError):
    """A grounded step that cannot become a safe, timed trajectory."""
