"""The SkillLibrary artifact: the checked library as plain data, and its schema hash.

The `spec` is the canonical form of the library: names are keys, so the order
of files and declarations does not matter; comments and layout are not in it;
lengths are metres and angles degrees. `schema_hash` is taken over `spec`
alone, so editing a comment or moving a skill to another file keeps it.
"""

from typing import Any

from maniskill.artifacts.hashing import content_hash
from maniskill.library import (
    AtomicSkillDef,
    Blank,
    CallDef,
    ContractDef,
    MetaSkillDef,
    NormalDef,
    PrimitiveArgValue,
    QuantityArg,
    RoleDef,
    SkillLibrary,
    StageDef,
)

API_VERSION = "maniskill/v1"


def _slot(value: object) -> object:
    return "?" if isinstance(value, Blank) else value


def _roles(roles: tuple[RoleDef, ...]) -> list[dict[str, Any]]:
    return [{"name": r.name, "optional": r.optional} for r in roles]


def _param(value: PrimitiveArgValue) -> object:
    if isinstance(value, Blank):
        return "?"
    if isinstance(value, QuantityArg):
        return {"value": value.value, "unit": value.unit}
    return str(value)


def _stage(stage: StageDef) -> dict[str, Any]:
    offset = None
    if stage.offset_class is not None:
        offset = {"class": _slot(stage.offset_class), "scale": str(stage.scale)}
    return {
        "name": stage.name,
        "mode": stage.mode,
        "primitive": stage.primitive,
        "params": {name: _param(value) for name, value in stage.args},
        "offset": offset,
        "tolerance": _slot(stage.tolerance),
        "gripper": stage.gripper,
        "touches": stage.touches,
        "point": stage.point,
    }


def normal_data(normal: NormalDef) -> dict[str, Any]:
    """A normal constraint as data (also the shape agents fill it in)."""
    data: dict[str, Any] = {"constraint": _slot(normal.constraint)}
    if normal.tolerance_deg is not None:
        data["tolerance_deg"] = normal.tolerance_deg
    if normal.range_deg is not None:
        data["range_deg"] = list(normal.range_deg)
        data["reference"] = normal.reference
    return data


def _contract(contract: ContractDef) -> dict[str, Any]:
    return {
        "keypoints": [
            {"label": k.label, "role": k.role, "description": _slot(k.description)}
            for k in contract.keypoints
        ],
        "normal": normal_data(contract.normal),
    }


def _call(call: CallDef) -> dict[str, Any]:
    return {"skill": call.skill, "roles": dict(call.bindings), "mode": call.mode}


def atomic_skill_data(skill: AtomicSkillDef) -> dict[str, Any]:
    """One atomic skill's schema and contract schema as plain data."""
    return {
        "roles": _roles(skill.roles),
        "contact": skill.contact,
        "arms": skill.arms,
        "modes": list(skill.modes),
        "verbs": list(skill.verbs),
        "pre": [str(c) for c in skill.pre],
        "post": [str(c) for c in skill.post],
        "stages": [_stage(s) for s in skill.stages],
        "contract": _contract(skill.contract),
        "slots": list(skill.slots()),
        "needs": [
            {k: v for k, v in n.as_dict().items() if k != "skill"} for n in skill.needs
        ],
    }


def _meta(meta: MetaSkillDef) -> dict[str, Any]:
    return {
        "roles": _roles(meta.roles),
        "verbs": list(meta.verbs),
        "rule": [str(c) for c in meta.body],
        "atomic": [_call(c) for c in meta.atomic],
        "arms": meta.arms,
    }


def library_spec(library: SkillLibrary) -> dict[str, Any]:
    """The canonical body of the library (what the schema hash covers)."""
    return {
        "predicates": {
            name: {"params": list(p.params), "meaning": p.meaning, "means": p.definition()}
            for name, p in sorted(library.predicates.items())
        },
        "offset_classes": {
            name: {
                "fraction": list(c.fraction),
                "floor_m": c.floor_m,
                "ceiling_m": c.ceiling_m,
            }
            for name, c in sorted(library.offset_classes.items())
        },
        "tolerance_classes": {
            name: {
                "position_m": list(c.position_m),
                "orientation_deg": list(c.orientation_deg),
            }
            for name, c in sorted(library.tolerance_classes.items())
        },
        "atomic_skills": {name: atomic_skill_data(s) for name, s in sorted(library.atomic.items())},
        "meta_skills": {name: _meta(m) for name, m in sorted(library.meta.items())},
    }


def schema_hash(library: SkillLibrary) -> str:
    """`sha256:<hex>` over the canonical library: unchanged by comments and layout."""
    return content_hash(library_spec(library))


def library_document(library: SkillLibrary) -> dict[str, Any]:
    """The whole SkillLibrary artifact (apiVersion, kind, metadata, spec)."""
    spec = library_spec(library)
    return {
        "apiVersion": API_VERSION,
        "kind": "SkillLibrary",
        "metadata": {
            "schema_hash": content_hash(spec),
            "sources": sorted(library.sources),
            "counts": {
                "atomic_skills": len(library.atomic),
                "meta_skills": len(library.meta),
                "predicates": len(library.predicates),
            },
        },
        "spec": spec,
    }
