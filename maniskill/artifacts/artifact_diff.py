"""`msf diff`: what changed between two artifacts, field path by field path.

`spec.contract.normal.constraint: upright → horizontal` reads better in a
review than a textual diff of YAML; lists are compared by index, mappings by
key, in the order of the first document (fields only in the second follow).
"""

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class FieldChange:
    """One field that differs: its dotted path and its two values (absent: None + flag)."""

    path: str
    before: Any
    after: Any
    kind: str  # "changed", "added", "removed"

    def __str__(self) -> str:
        if self.kind == "added":
            return f"+ {self.path}: {_show(self.after)}"
        if self.kind == "removed":
            return f"- {self.path}: {_show(self.before)}"
        return f"{self.path}: {_show(self.before)} → {_show(self.after)}"


def _show(value: Any) -> str:
    if isinstance(value, str):
        return value if value and value.strip() == value and "\n" not in value else repr(value)
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _join(prefix: str, key: object) -> str:
    return f"{prefix}.{key}" if prefix else str(key)


def _walk(before: Any, after: Any, prefix: str) -> Iterator[FieldChange]:
    if isinstance(before, dict) and isinstance(after, dict):
        for key in [*before, *(k for k in after if k not in before)]:
            path = _join(prefix, key)
            if key not in after:
                yield FieldChange(path, before[key], None, "removed")
            elif key not in before:
                yield FieldChange(path, None, after[key], "added")
            else:
                yield from _walk(before[key], after[key], path)
    elif isinstance(before, list) and isinstance(after, list):
        for i in range(max(len(before), len(after))):
            path = _join(prefix, i)
            if i >= len(after):
                yield FieldChange(path, before[i], None, "removed")
            elif i >= len(before):
                yield FieldChange(path, None, after[i], "added")
            else:
                yield from _walk(before[i], after[i], path)
    elif before != after or type(before) is not type(after):
        yield FieldChange(prefix or "<document>", before, after, "changed")


def diff_documents(before: Any, after: Any) -> list[FieldChange]:
    """Every leaf that differs between two parsed artifacts."""
    return list(_walk(before, after, ""))
