"""`msf diff`'s semantic diff: field paths, in document order."""

from maniskill.artifacts.artifact_diff import diff_documents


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
