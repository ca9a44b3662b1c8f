"""Versioned artifacts: deterministic YAML, JSON Schemas, hashing, atomic writes.

(`maniskill.artifacts.filled_skill` is imported on its own: it loads jsonschema.)
"""

from maniskill.artifacts.artifact_diff import FieldChange, diff_documents
from maniskill.artifacts.atomic_write import write_atomic, write_atomic_bytes
from maniskill.artifacts.hashing import canonical_json, content_hash
from maniskill.artifacts.yaml_io import dump_yaml, load_yaml

__all__ = [
    "FieldChange",
    "canonical_json",
    "content_hash",
    "diff_documents",
    "dump_yaml",
    "load_yaml",
    "write_atomic",
    "write_atomic_bytes",
]
