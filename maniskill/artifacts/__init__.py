"""Versioned artifacts: deterministic YAML, JSON Schemas, hashing, atomic writes.

(`maniskill.artifacts.filled_skill` is imported on its own: it loads jsonschema.)
"""

from maniskill.artifacts.artifact_diff import FieldChange, KindMismatch, diff_documents, diff_files
from maniskill.artifacts.atomic_write import write_atomic, write_atomic_bytes
from maniskill.artifacts.hashing import canonical_json, content_hash
from maniskill.artifacts.yaml_io import ArtifactFileError, dump_yaml, load_yaml, read_yaml

__all__ = [
    "ArtifactFileError",
    "FieldChange",
    "KindMismatch",
    "canonical_json",
    "content_hash",
    "diff_documents",
    "diff_files",
    "dump_yaml",
    "load_yaml",
    "read_yaml",
    "write_atomic",
    "write_atomic_bytes",
]
