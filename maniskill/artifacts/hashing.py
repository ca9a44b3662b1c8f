"""Content hashes over canonical JSON, so that equal content gives equal hashes."""

import hashlib
import json
from typing import Any


def canonical_json(data: Any) -> str:
    """`data` as JSON with sorted keys and no spaces: one text per value."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def content_hash(data: Any) -> str:
    """`sha256:<hex>` of `canonical_json(data)`."""
    return "sha256:" + hashlib.sha256(canonical_json(data).encode("utf-8")).hexdigest()
