"""Where the semantic checkers put the problems they find, in the order they find them.

One sink is made per `check_sources` call and passed to every checker; the one-job checks
that return their problems (`decomposition_check`, `needs_check`, `skill_effects_check`)
are reported into it. Nothing is raised until every checker has run.
"""

from collections.abc import Iterable, Mapping

from maniskill.dsl.diagnostics import Diagnostic, DslDiagnostics
from maniskill.dsl.source_pos import SourcePos

#: A problem as the one-job checks return it: where, and what.
Problem = tuple[SourcePos, str]


class DiagnosticSink:
    """The diagnostics found so far by the checkers of one library."""

    def __init__(self) -> None:
        self.diagnostics: list[Diagnostic] = []

    def error(self, pos: SourcePos, message: str) -> None:
        """Records one problem at `pos`."""
        self.diagnostics.append(Diagnostic(pos, message))

    def report(self, problems: Iterable[Problem]) -> None:
        """Records every (position, message) a one-job check returned, in order."""
        for pos, message in problems:
            self.error(pos, message)

    @property
    def clean(self) -> bool:
        """No problem has been found."""
        return not self.diagnostics

    def raise_if_any(self, source_lines: Mapping[str, list[str]] | None = None) -> None:
        """Raises every problem found, if any.

        Raises:
            DslDiagnostics: the problems, with `source_lines` to show each line.
        """
        if self.diagnostics:
            raise DslDiagnostics(self.diagnostics, source_lines)
