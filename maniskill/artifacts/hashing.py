"""Content hashes: over canonical JSON, so that equal content gives equal hashes, and over
files by their names and bytes."""

import hashlib
import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any


def canonical_json(data: Any) -> str:
    """`data` as JSON with sorted keys and no spaces: one text per value."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def content_hash(data: Any) -> str:
    """`sha256:<hex>` of `canonical_json(data)`."""
    return "sha256:" + hashlib.sha256(canonical_json(data).encode("utf-8")).hexdigest()


def files_hash(paths: Iterable[Path]) -> str:
    """`sha256:<hex>` over the files under `paths` (relative names and bytes, sorted)."""
    digest = hashlib.sha256()
    for root in paths:
        files = sorted(p for p in ([root] if root.is_file() else root.rglob("*")) if p.is_file())
        for path in files:
            name = path.name if root.is_file() else path.relative_to(root).as_posix()
            digest.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    return "sha256:" + digest.hexdigest()
