"""Checks of the `key: value` fields of a skill header or a stage: each key given once,
and every required key given."""

from collections.abc import Sequence
from typing import TypeVar

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.source_pos import SourcePos

_F = TypeVar("_F", ast.SkillField, ast.StageField)


def index_fields(fields: Sequence[_F], required: Sequence[str], owner: str, missing: str,
                 owner_pos: SourcePos, sink: DiagnosticSink) -> tuple[bool, dict[str, _F]]:
    """(no problem, the first field of each key).

    A repeated field is reported as `duplicate field 'k' in {owner}` at the repeat; a
    missing required one as `{missing} has no 'k' field` at `owner_pos`.
    """
    ok = True
    by_key: dict[str, _F] = {}
    for f in fields:
        if f.key in by_key:
            sink.error(f.pos, f"duplicate field {f.key!r} in {owner} (first at "
                       f"{by_key[f.key].pos})")
            ok = False
            continue
        by_key[f.key] = f
    for key in required:
        if key not in by_key:
            sink.error(owner_pos, f"{missing} has no {key!r} field")
            ok = False
    return ok, by_key
