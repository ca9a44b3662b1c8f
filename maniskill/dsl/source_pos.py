"""Where a piece of DSL text came from: file, line and column (1-based)."""

from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class SourcePos:
    """A span in a source file; lines and columns start at 1, the end is inclusive."""

    path: str
    line: int
    col: int
    end_line: int = 0
    end_col: int = 0

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.col}"


#: The position of things that have no source (built in code, e.g. by tests).
NOWHERE = SourcePos("<none>", 0, 0)
