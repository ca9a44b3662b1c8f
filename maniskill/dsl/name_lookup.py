"""Looking a written name up among the known ones, with "did you mean" when unknown."""

from collections.abc import Mapping
from typing import TypeVar

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.library import unknown_name

_T = TypeVar("_T")


def look_up(table: Mapping[str, _T], name: ast.Ident, kind: str, sink: DiagnosticSink
            ) -> _T | None:
    """What `name` names in `table`; None for a name it lacks, reported at the name as
    an unknown `kind` with the closest and all known names (sorted)."""
    found = table.get(name.name)
    if found is None:
        sink.error(name.pos, unknown_name(kind, name.name, sorted(table)))
    return found
