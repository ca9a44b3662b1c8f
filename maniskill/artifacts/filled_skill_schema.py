"""The JSON Schema of FilledSkill artifacts, generated from the library's `?` slots.

A FilledSkill is one atomic skill filled for one object in one context: its
contract (keypoint descriptions, normal constraint) and its template (each
stage's offset and tolerance class, and any blank primitive parameter).
Whatever the expert fixed is a `const` here, so an agent cannot change it;
whatever was `?` is the agent's choice among the library's classes.
`$defs` has one part per skill (`Grasp.contract`, `Grasp.template`), which the
Anthropic agent uses as its tools' input schemas.
"""

from itertools import permutations
from typing import Any

from maniskill.artifacts.ablations import ABLATIONS
from maniskill.artifacts.skill_library_document import API_VERSION, normal_data
from maniskill.dsl.primitive_catalog import PRIMITIVES, QUANTITY_BOUNDS, SYMBOLS
from maniskill.dsl.vocabulary import NORMAL_REFERENCES
from maniskill.library import AtomicSkillDef, Blank, SkillLibrary, StageDef

JSON_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"


def _obj(properties: dict[str, Any], required: list[str] | None = None) -> dict[str, Any]:
    return {
        "type": "object",
        "additionalProperties": False,
        "required": list(properties) if required is None else required,
        "properties": properties,
    }


def _normal_choice(tolerance_deg: float) -> dict[str, Any]:
    return {
        "oneOf": [
            _obj(
                {
                    "constraint": {"enum": ["upright", "horizontal"]},
                    "tolerance_deg": {"const": tolerance_deg},
                }
            ),
            _obj({"constraint": {"const": "none"}}),
            _obj(
                {
                    "constraint": {"const": "range"},
                    "tolerance_deg": {"const": tolerance_deg},
                    "range_deg": {
                        "type": "array",
                        "prefixItems": [
                            {"type": "number", "minimum": 0, "maximum": 180},
                            {"type": "number", "minimum": 0, "maximum": 180},
                        ],
                        "items": False,
                        "minItems": 2,
                    },
                    "reference": {"enum": list(NORMAL_REFERENCES)},
                }
            ),
        ]
    }


def contract_schema(skill: AtomicSkillDef) -> dict[str, Any]:
    """The schema of a filled contract of `skill`."""
    keypoints: dict[str, Any] = {}
    for k in skill.contract.keypoints:
        description: dict[str, Any] = (
            {"type": "string", "minLength": 1, "maxLength": 400}
            if isinstance(k.description, Blank)
            else {"const": k.description}
        )
        keypoints[k.label] = _obj({"role": {"const": k.role}, "description": description})
    normal = skill.contract.normal
    normal_schema = (
        _normal_choice(normal.tolerance_deg or 0.0)
        if isinstance(normal.constraint, Blank)
        else {"const": normal_data(normal)}
    )
    return {
        "title": f"{skill.name} contract",
        "description": f"What perception must ground for {skill.name}.",
        **_obj({"keypoints": _obj(keypoints), "normal": normal_schema}),
    }


def _param_schema(stage: StageDef, name: str, labels: tuple[str, ...]) -> dict[str, Any]:
    kind = PRIMITIVES[stage.primitive].param(name)
    assert kind is not None
    if kind in QUANTITY_BOUNDS:
        low, high, unit = QUANTITY_BOUNDS[kind]
        return _obj(
            {"value": {"type": "number", "minimum": low, "maximum": high}, "unit": {"const": unit}}
        )
    spelled = [
        form.spelled(choice)
        for form in SYMBOLS[kind]
        for choice in permutations(labels, form.keypoints)
    ]
    return {"enum": spelled}


def template_schema(skill: AtomicSkillDef, library: SkillLibrary) -> dict[str, Any]:
    """The schema of a filled motion template of `skill`."""
    offsets = sorted(library.offset_classes)
    tolerances = sorted(library.tolerance_classes)
    labels = tuple(k.label for k in skill.contract.keypoints)
    stages: dict[str, Any] = {}
    for stage in skill.stages:
        offset: dict[str, Any]
        if stage.offset_class is None:
            offset = {"const": None}
        elif isinstance(stage.offset_class, Blank):
            offset = {"enum": offsets}
        else:
            offset = {"const": stage.offset_class}
        tolerance = (
            {"enum": tolerances}
            if isinstance(stage.tolerance, Blank)
            else {"const": stage.tolerance}
        )
        properties: dict[str, Any] = {"offset": offset, "tolerance": tolerance}
        blanks = [n for n, v in stage.args if isinstance(v, Blank)]
        if blanks:
            properties["params"] = _obj({n: _param_schema(stage, n, labels) for n in blanks})
        stages[stage.name] = _obj(properties)
    return {
        "title": f"{skill.name} template",
        "description": f"The offset and tolerance class of each stage of {skill.name}.",
        **_obj({"stages": _obj(stages)}),
    }


def _metadata(library: SkillLibrary) -> dict[str, Any]:
    text = {"type": "string", "minLength": 1, "maxLength": 200}
    return _obj(
        {
            "skill": {"enum": sorted(library.atomic)},
            "object": text,
            "target": {"type": ["string", "null"], "minLength": 1, "maxLength": 200},
            "mode": {"type": ["string", "null"]},
            "kappa": {
                "type": ["object", "null"],
                "additionalProperties": False,
                "properties": {"rigidity": text, "size": text, "shape": text},
            },
            "context": _obj(
                {
                    "meta": {"type": ["string", "null"]},
                    "index": {"type": ["integer", "null"], "minimum": 0},
                    "downstream": {"type": "array", "items": {"type": "string"}},
                    "hints": {"type": "array", "items": text},
                }
            ),
            "ablation": {"enum": list(ABLATIONS)},
        }
    )


def _provenance() -> dict[str, Any]:
    return _obj(
        {
            "agent": {"type": "string", "minLength": 1},
            "model": {"type": ["string", "null"]},
            "schema_hash": {"type": "string", "pattern": "^sha256:[0-9a-f]{64}$"},
            "prompt_hash": {"type": "string", "pattern": "^sha256:[0-9a-f]{64}$"},
            "tokens": _obj(
                {
                    "contract": {"type": "integer", "minimum": 0},
                    "skill": {"type": "integer", "minimum": 0},
                }
            ),
            "cache_key": {"type": "string", "pattern": "^sha256:[0-9a-f]{64}$"},
            "seed": {"type": ["integer", "null"]},
            "kappa_source": {"enum": ["given", "name", "default", "model"]},
            "notes": {"type": "array", "items": {"type": "string"}},
            "warnings": {"type": "array", "items": {"type": "string"}},
        },
        required=["agent", "model", "schema_hash", "prompt_hash", "tokens"],
    )


def filled_skill_schema(library: SkillLibrary) -> dict[str, Any]:
    """The JSON Schema (2020-12) of every FilledSkill this library admits."""
    defs: dict[str, Any] = {
        "metadata": _metadata(library),
        "provenance": _provenance(),
    }
    variants: list[dict[str, Any]] = []
    for name, skill in sorted(library.atomic.items()):
        defs[f"{name}.contract"] = contract_schema(skill)
        defs[f"{name}.template"] = template_schema(skill, library)
        variants.append(
            {
                "properties": {
                    "metadata": {"properties": {"skill": {"const": name}}},
                    "spec": _obj(
                        {
                            "contract": {"$ref": f"#/$defs/{name}.contract"},
                            "template": {"$ref": f"#/$defs/{name}.template"},
                            "rationale": {"type": "string", "maxLength": 2000},
                        },
                        required=["contract", "template"],
                    ),
                }
            }
        )
    return {
        "$schema": JSON_SCHEMA_DIALECT,
        "$id": f"{API_VERSION}/FilledSkill",
        "title": "FilledSkill",
        "description": (
            "One atomic skill filled for one object and task context: the contract that "
            "perception grounds and the motion template the compiler instantiates."
        ),
        "type": "object",
        "additionalProperties": False,
        "required": ["apiVersion", "kind", "metadata", "spec", "provenance"],
        "properties": {
            "apiVersion": {"const": API_VERSION},
            "kind": {"const": "FilledSkill"},
            "metadata": {"$ref": "#/$defs/metadata"},
            "spec": {"type": "object"},
            "provenance": {"$ref": "#/$defs/provenance"},
        },
        "oneOf": variants,
        "$defs": defs,
    }
