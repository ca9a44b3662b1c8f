"""Diagnostics of DSL sources and the errors that carry them.

A diagnostic prints as `path:line:col: error: message`, then the source line
and a caret under the column, the way compilers do.
"""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from maniskill.dsl.source_pos import SourcePos
from maniskill.exceptions import DslError


@dataclass(frozen=True, order=True)
class Diagnostic:
    """One problem found in a source, at a position."""

    pos: SourcePos
    message: str

    def render(self, source_lines: Mapping[str, list[str]] | None = None) -> str:
        """`path:line:col: error: message`, plus the line and a caret when known.

        Args:
            source_lines: the text of each file by path, split into lines.
        """
        head = f"{self.pos}: error: {self.message}"
        lines = (source_lines or {}).get(self.pos.path)
        if not lines or not 1 <= self.pos.line <= len(lines):
            return head
        text = lines[self.pos.line - 1].rstrip("\n").expandtabs(1)
        caret = " " * (max(self.pos.col, 1) - 1) + "^"
        return f"{head}\n    {text}\n    {caret}"


class DslDiagnostics(DslError):
    """Sources with one or more problems; `diagnostics` has all of them, sorted.

    Raised by the parser (syntax), the reader (size, encoding) and the checker
    (names, references, cycles). `source_lines` lets the CLI show each line.
    """

    def __init__(
        self,
        diagnostics: Iterable[Diagnostic],
        source_lines: Mapping[str, list[str]] | None = None,
    ) -> None:
        self.diagnostics: tuple[Diagnostic, ...] = tuple(sorted(set(diagnostics)))
        self.source_lines: dict[str, list[str]] = dict(source_lines or {})
        count = len(self.diagnostics)
        summary = f"{count} error{'s' if count != 1 else ''}"
        super().__init__("\n".join([*(d.render() for d in self.diagnostics), summary]))

    def render(self) -> str:
        """Every diagnostic with its source line and caret, then the count."""
        parts = [d.render(self.source_lines) for d in self.diagnostics]
        count = len(self.diagnostics)
        parts.append(f"{count} error{'s' if count != 1 else ''}")
        return "\n".join(parts)


class DslSyntaxError(DslDiagnostics):
    """Text that does not follow the grammar (at `pos`)."""

    def __init__(
        self,
        diagnostics: Iterable[Diagnostic],
        source_lines: Mapping[str, list[str]] | None = None,
    ) -> None:
        super().__init__(diagnostics, source_lines)
        self.pos: SourcePos = self.diagnostics[0].pos


class DslInputError(DslDiagnostics):
    """A file refused before parsing: too large, binary, not UTF-8, unreadable."""
