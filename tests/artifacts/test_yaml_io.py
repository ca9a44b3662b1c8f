"""`read_yaml`, the one reader of YAML files: as strict as the DSL sources' reader."""

from pathlib import Path

import pytest

from maniskill.artifacts.yaml_io import (
    MAX_YAML_BYTES,
    ArtifactFileError,
    dump_yaml,
    load_yaml,
    read_yaml,
)
from maniskill.exceptions import FileFieldError


def _refused(path: Path) -> str:
    with pytest.raises(ArtifactFileError) as caught:
        read_yaml(path)
    assert caught.value.path == path
    return str(caught.value)


def test_reads_a_mapping(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_text("apiVersion: maniskill/v1\nkind: FilledSkill\nlist: [1, 2]\n")
    assert read_yaml(path) == {"apiVersion": "maniskill/v1", "kind": "FilledSkill",
                               "list": [1, 2]}


def test_a_key_twice_is_refused_with_both_lines(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_text("kind: FilledSkill\nspec:\n  contract: 1\n  contract: 2\n")
    assert _refused(path) == (
        f"{path}: not valid YAML at line 4, column 3: key 'contract' appears twice in a "
        "mapping (first at line 3)"
    )


def test_merge_keys_are_not_duplicates() -> None:
    assert load_yaml("base: &b {x: 1}\nd:\n  <<: *b\n  y: 2\n") == {
        "base": {"x": 1}, "d": {"x": 1, "y": 2}}


def test_non_utf8_bytes_are_refused_with_their_place(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_bytes(b"kind: FilledSkill\nname: caf\xe9\n")
    assert _refused(path) == (
        f"{path}: invalid UTF-8 byte 0xe9 at line 2, column 10; YAML files must be UTF-8"
    )


def test_a_binary_file_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_bytes(b"kind: x\n\x00\x01")
    assert _refused(path) == (
        f"{path}: binary file (NUL byte at line 2, column 1); expected YAML text"
    )


def test_a_file_over_the_cap_is_refused_unread(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_bytes(b"kind: x\n" + b"#" * 3_000_000)
    assert MAX_YAML_BYTES == 1_000_000
    assert _refused(path) == (
        f"{path}: file is 3,000,008 bytes; YAML files are limited to 1,000,000 bytes and this "
        "one was not read"
    )


def test_missing_folder_and_not_yaml(tmp_path: Path) -> None:
    assert _refused(tmp_path / "gone.yaml") == f"{tmp_path / 'gone.yaml'}: file does not exist"
    assert _refused(tmp_path) == f"{tmp_path}: is a folder, not a file"
    path = tmp_path / "a.yaml"
    path.write_text("kind: [unclosed\n")
    assert _refused(path) == (
        f"{path}: not valid YAML at line 2, column 1: did not find expected ',' or ']'"
    )


def test_a_stage_error_type_is_raised_when_given(tmp_path: Path) -> None:
    class StageFileError(FileFieldError):
        pass

    with pytest.raises(StageFileError) as caught:
        read_yaml(tmp_path / "gone.yaml", lambda path, problem: StageFileError(path, "", problem))
    assert caught.value.problem == "file does not exist"


def test_what_is_dumped_reads_back(tmp_path: Path) -> None:
    data = {"b": [1, {"c": "é"}], "a": None}
    path = tmp_path / "a.yaml"
    path.write_text(dump_yaml(data), encoding="utf-8")
    assert read_yaml(path) == data
