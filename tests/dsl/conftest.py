"""Fixtures of the DSL tests: small libraries written to temporary files."""

from collections.abc import Callable
from pathlib import Path

import pytest

LibraryWriter = Callable[..., list[Path]]


@pytest.fixture
def write_library(tmp_path: Path) -> LibraryWriter:
    """Writes `name=text` pairs under tmp_path (keys use `_` for `.`: `a_skill`)."""

    def write(**files: str) -> list[Path]:
        paths = []
        for key, text in files.items():
            name = key.rsplit("_", 1)
            path = tmp_path / f"{name[0]}.{name[1]}"
            path.write_text(text, encoding="utf-8")
            paths.append(path)
        return paths

    return write
