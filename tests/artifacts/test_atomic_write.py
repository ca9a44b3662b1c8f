"""Atomic writes: the whole file or the old one, with the usual permissions."""

import os
from pathlib import Path

import pytest

from maniskill.artifacts import atomic_write
from maniskill.artifacts.atomic_write import write_atomic


def test_writes_the_text_with_umask_permissions(tmp_path: Path) -> None:
    target = tmp_path / "deep" / "file.yaml"
    write_atomic(target, "a: 1\n")
    assert target.read_text() == "a: 1\n"
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    assert [p.name for p in target.parent.iterdir()] == ["file.yaml"]


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "file.yaml"
    target.write_text("old\n")

    def broken_replace(src: str, dst: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic_write.os, "replace", broken_replace)
    with pytest.raises(OSError):
        write_atomic(target, "new\n")
    assert target.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["file.yaml"]


def test_an_error_names_the_target_not_the_temporary(tmp_path: Path) -> None:
    target = tmp_path / "file.yaml"
    target.mkdir()  # a folder where the file should go
    with pytest.raises(IsADirectoryError) as caught:
        write_atomic(target, "new\n")
    assert caught.value.filename == str(target)
    assert str(caught.value) == f"[Errno 21] Is a directory: '{target}'"
    assert [p.name for p in tmp_path.iterdir()] == ["file.yaml"]
