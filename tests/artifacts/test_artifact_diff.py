"""`msf diff`'s semantic diff: field paths, in document order."""

from pathlib import Path

import pytest

from maniskill.artifacts.artifact_diff import (
    KindMismatch,
    diff_documents,
    diff_files,
    read_document,
)
from maniskill.artifacts.yaml_io import ArtifactFileError


def test_changed_added_and_removed_fields_by_path() -> None:
    before = {
        "spec": {"contract": {"normal": {"constraint": "upright", "tolerance_deg": 20.0}}},
        "list": [1, 2, 3],
        "gone": "x",
    }
    after = {
        "spec": {"contract": {"normal": {"constraint": "horizontal", "tolerance_deg": 20.0}}},
        "list": [1, 5],
        "new": None,
    }
    assert [str(c) for c in diff_documents(before, after)] == [
        "spec.contract.normal.constraint: upright → horizontal",
        "list.1: 2 → 5",
        "- list.2: 3",
        "- gone: x",
        "+ new: null",
    ]


def test_equal_documents_have_no_changes() -> None:
    document = {"a": [{"b": 1}], "c": "d"}
    assert diff_documents(document, {"a": [{"b": 1}], "c": "d"}) == []


def test_type_changes_and_odd_strings_are_visible() -> None:
    changes = diff_documents({"a": 1, "b": " padded", "c": True}, {"a": "1", "b": "", "c": False})
    assert [str(c) for c in changes] == ["a: 1 → 1", "b: ' padded' → ''", "c: true → false"]


def test_diff_files_compares_two_artifacts_of_one_kind(tmp_path: Path) -> None:
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("kind: FilledSkill\nspec: {mode: tilt}\n")
    b.write_text("kind: FilledSkill\nspec: {mode: turn}\n")
    assert [str(c) for c in diff_files(a, b)] == ["spec.mode: tilt → turn"]


def test_diff_files_refuses_two_kinds(tmp_path: Path) -> None:
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("kind: FilledSkill\n")
    b.write_text("apiVersion: maniskill/v1\n")
    with pytest.raises(KindMismatch) as caught:
        diff_files(a, b)
    assert caught.value.kinds == ("FilledSkill", None)
    assert str(caught.value) == (
        f"cannot compare {a} (kind FilledSkill) with {b} (no kind): a diff needs two "
        "artifacts of one kind"
    )


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("", "empty file; an artifact has apiVersion, kind and a body"),
        ("{}\n", "empty file; an artifact has apiVersion, kind and a body"),
        ("- kind: FilledSkill\n", "not an artifact: its top level is not a mapping"),
    ],
)
def test_read_document_refuses_empty_files_and_lists(
    tmp_path: Path, text: str, problem: str
) -> None:
    path = tmp_path / "a.yaml"
    path.write_text(text)
    with pytest.raises(ArtifactFileError) as caught:
        read_document(path)
    assert str(caught.value) == f"{path}: {problem}"
