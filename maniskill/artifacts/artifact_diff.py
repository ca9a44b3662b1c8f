"""`msf diff`: what changed between two artifacts, field path by field path.

`spec.contract.normal.constraint: upright → horizontal` reads better in a
review than a textual diff of YAML; lists are compared by index, mappings by
key, in the order of the first document (fields only in the second follow).
Only two documents of one kind are compared: a FilledSkill is not diffed against a
SkillLibrary, and an empty file is no document at all.
"""

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.artifacts.yaml_io import ArtifactFileError, read_yaml
from maniskill.exceptions import ArtifactError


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


class KindMismatch(ArtifactError):
    """Two artifacts of different kinds (`kinds`: each file's `kind`, None if it has none)."""

    def __init__(self, paths: tuple[Path, Path], kinds: tuple[str | None, str | None]) -> None:
        self.paths = paths
        self.kinds = kinds
        shown = [
            f"{p} ({f'kind {k}' if k else 'no kind'})" for p, k in zip(paths, kinds, strict=True)
        ]
        super().__init__(
            f"cannot compare {shown[0]} with {shown[1]}: a diff needs two artifacts of one kind"
        )


def read_document(path: Path) -> dict[str, Any]:
    """One file to diff: a YAML mapping (see `read_yaml`).

    Raises:
        ArtifactFileError: unreadable or not YAML, empty, or its root is not a mapping.
    """
    document = read_yaml(path)
    if document is None or document == {}:
        raise ArtifactFileError(path, "empty file; an artifact has apiVersion, kind and a body")
    if not isinstance(document, dict):
        raise ArtifactFileError(path, "not an artifact: its top level is not a mapping")
    return document


def diff_files(before: Path, after: Path) -> list[FieldChange]:
    """Every leaf that differs between the artifacts in two files (see `diff_documents`).

    Raises:
        ArtifactFileError: a file is unreadable, not YAML, empty or not a mapping.
        KindMismatch: the two are of different kinds.
    """
    first, second = read_document(before), read_document(after)
    kinds = (_kind(first), _kind(second))
    if kinds[0] != kinds[1]:
        raise KindMismatch((before, after), kinds)
    return diff_documents(first, second)


def _kind(document: dict[str, Any]) -> str | None:
    kind = document.get("kind")
    return None if kind is None else str(kind)
