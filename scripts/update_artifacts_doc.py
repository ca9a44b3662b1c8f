"""Rewrites the example FilledSkill in docs/artifacts.md from a fresh offline fill.

Run after changing the library or the offline agent's knowledge files:
    .venv/bin/python scripts/update_artifacts_doc.py
(tests/fill/test_artifacts_doc.py fails until the example is current).
"""

import re
import tempfile
from pathlib import Path

from maniskill.dsl.loader import load_library
from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.resources import data_dir

DOC = Path(__file__).resolve().parents[1] / "docs/artifacts.md"


def main() -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    with tempfile.TemporaryDirectory() as root:
        result = fill(
            request_for_step(library, "Grasp", "black cup", meta="Pour"),
            library,
            OfflineAgent(),
            Path(root),
        )
        example = result.path.read_text(encoding="utf-8")
        name = result.path.name
    text = DOC.read_text(encoding="utf-8")
    text = re.sub(r"```yaml\n.*?```", lambda _: f"```yaml\n{example}```", text, count=1, flags=re.S)
    # The file name the fill printed (its cache key's hash) beside the example.
    text = re.sub(r"black-cup--[0-9a-f]+\.yaml \(cache miss", f"{name} (cache miss", text)
    DOC.write_text(text, encoding="utf-8")
    print(f"updated {DOC}")


if __name__ == "__main__":
    main()
