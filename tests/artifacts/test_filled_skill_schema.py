"""The FilledSkill JSON Schema generated from the `?` slots."""

import copy
from typing import Any

import jsonschema
import pytest

from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.dsl.loader import load_library
from maniskill.resources import data_dir

HASH = "sha256:" + "0" * 64


@pytest.fixture(scope="module")
def schema() -> dict[str, Any]:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    return filled_skill_schema(library)


def filled_grasp() -> dict[str, Any]:
    return {
        "apiVersion": "maniskill/v1",
        "kind": "FilledSkill",
        "metadata": {
            "skill": "Grasp",
            "object": "black cup",
            "target": None,
            "mode": None,
            "kappa": {"rigidity": "rigid", "size": "medium", "shape": "cylinder"},
            "context": {
                "meta": "Pour",
                "index": 0,
                "downstream": ["MoveTo", "Rotate"],
                "hints": [],
            },
            "ablation": "none",
        },
        "spec": {
            "contract": {
                "keypoints": {
                    "grasp_left": {"role": "held", "description": "left side of the cup body"},
                    "grasp_right": {"role": "held", "description": "right side of the cup body"},
                },
                "normal": {"constraint": "horizontal", "tolerance_deg": 20.0},
            },
            "template": {
                "stages": {
                    "pre_grasp2": {"offset": "far", "tolerance": "loose"},
                    "pre_grasp1": {"offset": "close", "tolerance": "moderate"},
                    "grasp": {"offset": None, "tolerance": "precise"},
                    "post_grasp": {"offset": "close", "tolerance": "moderate"},
                    "retract": {"offset": "medium", "tolerance": "loose"},
                }
            },
        },
        "provenance": {
            "agent": "offline",
            "model": None,
            "schema_hash": HASH,
            "prompt_hash": HASH,
            "tokens": {"contract": 0, "skill": 0},
        },
    }


def errors(schema: dict[str, Any], document: dict[str, Any]) -> list[str]:
    validator = jsonschema.Draft202012Validator(schema)
    return sorted(
        "/".join(str(p) for p in e.absolute_path) or "<root>"
        for e in validator.iter_errors(document)
    )


def test_schema_is_a_valid_2020_12_schema(schema: dict[str, Any]) -> None:
    jsonschema.Draft202012Validator.check_schema(schema)
    assert sorted(k for k in schema["$defs"] if "." in k) == [
        f"{s}.{part}"
        for s in ["Grasp", "MoveTo", "Press", "Release", "Rotate"]
        for part in ["contract", "template"]
    ]


def test_a_filled_grasp_validates(schema: dict[str, Any]) -> None:
    assert errors(schema, filled_grasp()) == []


def test_expert_fixed_fields_are_constants(schema: dict[str, Any]) -> None:
    document = filled_grasp()
    document["spec"]["template"]["stages"]["grasp"]["tolerance"] = "loose"
    assert errors(schema, document) != []
    contract = schema["$defs"]["Grasp.template"]["properties"]["stages"]["properties"]["grasp"]
    assert contract["properties"]["tolerance"] == {"const": "precise"}
    assert contract["properties"]["offset"] == {"const": None}


def test_blank_slots_take_only_the_librarys_classes(schema: dict[str, Any]) -> None:
    stage = schema["$defs"]["Grasp.template"]["properties"]["stages"]["properties"]["pre_grasp2"]
    assert stage["properties"]["offset"] == {"enum": ["close", "far", "medium"]}
    assert stage["properties"]["tolerance"] == {"enum": ["loose", "moderate", "precise"]}
    document = filled_grasp()
    document["spec"]["template"]["stages"]["pre_grasp2"]["offset"] = "very far"
    assert errors(schema, document) != []


def test_missing_stage_or_keypoint_is_rejected(schema: dict[str, Any]) -> None:
    document = filled_grasp()
    del document["spec"]["contract"]["keypoints"]["grasp_right"]
    assert errors(schema, document) != []
    grasp_contract = schema["$defs"]["Grasp.contract"]
    validator = jsonschema.Draft202012Validator(grasp_contract)
    bad = copy.deepcopy(filled_grasp()["spec"]["contract"])
    del bad["keypoints"]["grasp_right"]
    assert [e.message for e in validator.iter_errors(bad)] == [
        "'grasp_right' is a required property"
    ]


def test_normal_slot_offers_every_constraint_form(schema: dict[str, Any]) -> None:
    validator = jsonschema.Draft202012Validator(schema["$defs"]["Grasp.contract"])
    base = filled_grasp()["spec"]["contract"]
    for normal, valid in [
        ({"constraint": "upright", "tolerance_deg": 20.0}, True),
        ({"constraint": "none"}, True),
        (
            {
                "constraint": "range",
                "tolerance_deg": 20.0,
                "range_deg": [30, 60],
                "reference": "world_z",
            },
            True,
        ),
        ({"constraint": "upright", "tolerance_deg": 5.0}, False),
        ({"constraint": "diagonal", "tolerance_deg": 20.0}, False),
    ]:
        assert validator.is_valid({**base, "normal": normal}) is valid, normal


def test_blank_primitive_parameters_are_schema_fields(schema: dict[str, Any]) -> None:
    press = schema["$defs"]["Press.template"]["properties"]["stages"]["properties"]["press"]
    assert press["properties"]["params"]["properties"]["depth"] == {
        "type": "object",
        "additionalProperties": False,
        "required": ["value", "unit"],
        "properties": {
            "value": {"type": "number", "minimum": 0.0, "maximum": 0.1},
            "unit": {"const": "m"},
        },
    }


def test_the_skill_named_in_metadata_selects_the_spec_shape(schema: dict[str, Any]) -> None:
    document = filled_grasp()
    document["metadata"]["skill"] = "Release"
    assert errors(schema, document) != []
