"""The SkillLibrary artifact: schema-valid, deterministic, hashed over meaning only."""

import json
import shutil
from pathlib import Path

import jsonschema
import pytest

from maniskill.artifacts.skill_library_document import library_document, schema_hash
from maniskill.artifacts.yaml_io import dump_yaml, load_yaml
from maniskill.dsl.library_compiler import build_outputs, compile_library
from maniskill.dsl.loader import load_library
from maniskill.resources import data_dir

SCHEMA = json.loads(
    (Path(__file__).parents[2] / "maniskill/artifacts/schemas/SkillLibrary.schema.json").read_text()
)


@pytest.fixture
def library_copy(tmp_path: Path) -> Path:
    """A copy of the shipped sources to edit."""
    root = tmp_path / "lib"
    shutil.copytree(data_dir("skills"), root / "skills")
    shutil.copytree(data_dir("contracts"), root / "contracts")
    return root


def hash_of(root: Path) -> str:
    return schema_hash(load_library([root / "skills", root / "contracts"]).library)


def test_compiled_document_is_valid_against_its_schema(tmp_path: Path) -> None:
    compile_library([data_dir("skills"), data_dir("contracts")], tmp_path / "out")
    document = load_yaml((tmp_path / "out/skill_library.yaml").read_text())
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    jsonschema.validate(document, SCHEMA, cls=jsonschema.Draft202012Validator)
    assert document["kind"] == "SkillLibrary"
    assert document["apiVersion"] == "maniskill/v1"
    assert list(document["spec"]["atomic_skills"]) == [
        "Grasp",
        "MoveTo",
        "Press",
        "Release",
        "Rotate",
    ]


def test_schema_rejects_a_broken_document(tmp_path: Path) -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    document = library_document(library)
    document["spec"]["atomic_skills"]["Grasp"]["contact"] = "grab"
    with pytest.raises(jsonschema.ValidationError) as caught:
        jsonschema.validate(document, SCHEMA, cls=jsonschema.Draft202012Validator)
    assert list(caught.value.absolute_path) == ["spec", "atomic_skills", "Grasp", "contact"]


def test_compiling_twice_gives_byte_identical_files(tmp_path: Path) -> None:
    sources = [data_dir("skills"), data_dir("contracts")]
    first = compile_library(sources, tmp_path / "a")
    second = compile_library(sources, tmp_path / "b")
    for a, b in zip(first.files, second.files, strict=True):
        assert a.read_bytes() == b.read_bytes(), a.name
    assert [p.relative_to(tmp_path / "a").as_posix() for p in first.files] == [
        "skill_library.yaml",
        "schemas/SkillLibrary.schema.json",
        "schemas/FilledSkill.schema.json",
    ]


def test_outputs_do_not_depend_on_source_order() -> None:
    files = [data_dir("skills"), data_dir("contracts")]
    library = load_library(files).library
    reordered = load_library(files[::-1]).library
    assert build_outputs(library) == build_outputs(reordered)


def test_editing_a_comment_keeps_the_hash(library_copy: Path) -> None:
    before = hash_of(library_copy)
    grasp = library_copy / "skills/grasp.skill"
    grasp.write_text(grasp.read_text().replace("# pre-grasp2:", "# far stand-off:") + "\n# end\n")
    assert hash_of(library_copy) == before


def test_moving_a_declaration_to_another_file_keeps_the_hash(library_copy: Path) -> None:
    before = hash_of(library_copy)
    meta = library_copy / "skills/meta.skill"
    text = meta.read_text()
    stack = text[text.index("# Stack:") :]
    meta.write_text(text.replace(stack, ""))
    (library_copy / "skills/stack.skill").write_text(stack)
    assert hash_of(library_copy) == before


def test_changing_a_class_changes_the_hash(library_copy: Path) -> None:
    before = hash_of(library_copy)
    classes = library_copy / "skills/classes.skill"
    classes.write_text(classes.read_text().replace("0.15 .. 0.35 x", "0.2 .. 0.35 x"))
    assert hash_of(library_copy) != before


def test_yaml_dump_is_stable_and_round_trips() -> None:
    data = {"b": [1, {"z": None, "a": "é"}], "a": 0.1}
    text = dump_yaml(data)
    assert text == "b:\n- 1\n- z: null\n  a: é\na: 0.1\n"
    assert load_yaml(text) == data
