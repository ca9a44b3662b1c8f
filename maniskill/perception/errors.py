"""The errors of perception's inputs: each names the view, the field and what was wrong.

`PerceptionError` derives from `maniskill.exceptions.ManiskillError`, so the CLI reports
these as bad input (exit code 1).
"""

from collections.abc import Iterable

from maniskill.exceptions import ManiskillError


class PerceptionError(ManiskillError):
    """Observations or views that perception cannot use."""


class ObservationError(PerceptionError):
    """A view, calibration or observation whose data do not fit together.

    Keeps the record (`what`, e.g. "view 'wrist_left'"), the field and the problem.
    """

    def __init__(self, what: str, field: str, problem: str) -> None:
        self.what = what
        self.field = field
        self.problem = problem
        super().__init__(f"{what}: field '{field}': {problem}")


class UnknownViewError(PerceptionError):
    """A view or instance name an observation does not have; keeps it and the known ones."""

    def __init__(self, name: str, known: Iterable[str], kind: str = "view") -> None:
        self.name = name
        self.kind = kind
        self.known = tuple(sorted(known))
        super().__init__(f"unknown {kind} '{name}'; known: {', '.join(self.known) or 'none'}")
