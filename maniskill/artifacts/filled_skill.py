"""FilledSkill artifacts on disk: where they live, how they are validated, read and written.

A FilledSkill lives at `<root>/<skill>/<object-slug>--<context digest>.yaml`,
so two fills that differ in anything (object, target, mode, meta skill and
index, hints, ablation) never share a file. Every write and every read is
validated against the library's FilledSkill schema; errors name the file and
the JSON path.
"""

from pathlib import Path
from typing import Any

import jsonschema

from maniskill.artifacts.atomic_write import write_atomic
from maniskill.artifacts.yaml_io import dump_yaml, read_yaml
from maniskill.exceptions import ArtifactError


def schema_errors(document: Any, schema: dict[str, Any]) -> list[str]:
    """`json.path: message` for every violation, sorted; empty when valid."""
    validator = jsonschema.Draft202012Validator(schema)
    found: list[str] = []
    for error in validator.iter_errors(document):
        # oneOf failures hide the useful message in their context: take the deepest.
        leaves = [error, *error.context] if error.context else [error]
        deepest = max(leaves, key=lambda e: len(e.absolute_path))
        path = ".".join(str(p) for p in deepest.absolute_path) or "<document>"
        found.append(f"{path}: {deepest.message}")
    return sorted(set(found))


class InvalidArtifact(ArtifactError):
    """A document that does not match its schema."""

    def __init__(self, path: Path | str, errors: list[str]) -> None:
        self.path = str(path)
        self.errors = errors
        lines = "\n".join(f"  {e}" for e in errors)
        super().__init__(f"{path}: not a valid FilledSkill:\n{lines}")


def validate_filled(document: Any, schema: dict[str, Any], path: Path | str) -> None:
    """Raises `InvalidArtifact` (naming `path` and each JSON path) unless valid."""
    errors = schema_errors(document, schema)
    if errors:
        raise InvalidArtifact(path, errors)


def write_filled(path: Path, document: dict[str, Any], schema: dict[str, Any]) -> None:
    """Validates `document`, then writes it atomically and deterministically.

    Raises:
        InvalidArtifact: the document does not match the schema (nothing written).
    """
    validate_filled(document, schema, path)
    write_atomic(path, dump_yaml(document))


def load_filled(path: Path, schema: dict[str, Any]) -> dict[str, Any]:
    """Reads and validates one FilledSkill.

    Raises:
        ArtifactError: missing, unreadable, not YAML (see `read_yaml`), or invalid (with
            JSON paths).
    """
    document = read_yaml(path)
    validate_filled(document, schema, path)
    assert isinstance(document, dict)
    return document
