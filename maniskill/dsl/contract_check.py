"""Checks of contracts: keypoints on the skill's roles, and one normal constraint.

A contract belongs to an atomic skill that exists; its keypoints are named once, each on
one of the skill's roles with a description or `?`; its one `normal:` is `upright`,
`horizontal`, `none`, an angle range from a reference or `?`, with a tolerance of
0 .. 90 deg (but `none`, which takes none).
"""

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.declaration_index import DeclarationIndex
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.unit_check import check_angle
from maniskill.library import BLANK, ContractDef, KeypointDef, NormalDef, unknown_name


def check_orphan_contracts(index: DeclarationIndex, sink: DiagnosticSink) -> None:
    """Reports each contract for a skill that does not exist or is a meta skill."""
    for name, contract in index.contracts.items():
        skill = index.skills.get(name)
        if skill is None:
            sink.error(contract.skill.pos, "contract for a skill that does not exist: "
                       + unknown_name("skill", name, sorted(index.atomic)))
        elif isinstance(skill, ast.MetaSkill):
            sink.error(contract.skill.pos, f"contracts belong to atomic skills; {name!r} is a "
                       f"meta skill ({skill.pos})")


def check_contract(contract: ast.Contract, roles: tuple[str, ...], sink: DiagnosticSink
                   ) -> ContractDef | None:
    """The contract of a skill with `roles`, or None if it has a problem (in `sink`)."""
    name = contract.skill.name
    ok, keypoints = _keypoints(contract, roles, sink)
    if not contract.normals:
        sink.error(contract.skill.pos, f"contract {name!r} has no 'normal'; give upright, "
                   "horizontal, none, an angle range (e.g. 30 .. 60 deg from world_z) or ?")
        return None
    for extra in contract.normals[1:]:
        sink.error(extra.pos, f"duplicate 'normal' in contract {name!r} "
                   f"(first at {contract.normals[0].pos})")
        ok = False
    normal = _normal(contract.normals[0], sink)
    if normal is None or not ok:
        return None
    return ContractDef(name, tuple(keypoints), normal)


def _keypoints(contract: ast.Contract, roles: tuple[str, ...], sink: DiagnosticSink
               ) -> tuple[bool, list[KeypointDef]]:
    """(no problem, the keypoints that are well placed)."""
    name = contract.skill.name
    ok = True
    keypoints: list[KeypointDef] = []
    seen: dict[str, ast.Keypoint] = {}
    for kp in contract.keypoints:
        if kp.label.name in seen:
            sink.error(kp.label.pos, f"duplicate keypoint {kp.label.name!r} in contract "
                       f"{name!r} (first at {seen[kp.label.name].pos})")
            ok = False
            continue
        seen[kp.label.name] = kp
        if kp.role.name not in roles:
            sink.error(kp.role.pos, f"keypoint {kp.label.name!r} lies on {kp.role.name!r}, "
                       f"which is not a role of {name!r}; its roles: "
                       f"{', '.join(roles) if roles else 'none'}")
            ok = False
            continue
        description = BLANK if isinstance(kp.description, ast.Hole) else kp.description
        if isinstance(description, str) and not description.strip():
            sink.error(kp.pos, f"keypoint {kp.label.name!r} has an empty description; "
                       "write one or leave ? for the contract agent")
            ok = False
        keypoints.append(KeypointDef(kp.label.name, kp.role.name, description))
    return ok, keypoints


def _normal(n: ast.NormalConstraint, sink: DiagnosticSink) -> NormalDef | None:
    ok, tolerance = _tolerance(n, sink)
    if not ok:
        return None
    spec = n.spec
    if isinstance(spec, ast.NamedNormal) and spec.name.name == "none":
        if n.tolerance is not None:
            sink.error(n.tolerance.pos, "normal 'none' takes no tolerance")
            return None
        return NormalDef("none")
    if tolerance is None:
        sink.error(n.pos, "this normal constraint needs a tolerance, e.g. 'tolerance 15 deg'")
        return None
    if isinstance(spec, ast.Hole):
        return NormalDef(BLANK, tolerance)
    if isinstance(spec, ast.NamedNormal):
        if spec.name.name not in vocab.NORMAL_NAMES:
            sink.error(spec.name.pos, unknown_name(
                "normal constraint", spec.name.name,
                [*vocab.NORMAL_NAMES, "<a> .. <b> deg from <reference>", "?"]))
            return None
        return NormalDef(spec.name.name, tolerance)
    return range_normal(spec, tolerance, sink)


def _tolerance(n: ast.NormalConstraint, sink: DiagnosticSink) -> tuple[bool, float | None]:
    """(no problem, the tolerance [deg] or None where none is written)."""
    if n.tolerance is None:
        return True, None
    if not check_angle(n.tolerance, "a normal's tolerance", sink):
        return False, None
    tolerance = n.tolerance.si
    if not 0 <= tolerance <= 90:
        sink.error(n.tolerance.pos, f"a normal's tolerance must be 0 .. 90 deg; got "
                   f"{tolerance:g} deg")
        return False, None
    return True, tolerance


def range_normal(spec: ast.RangeNormal, tolerance: float, sink: DiagnosticSink
                  ) -> NormalDef | None:
    """`a .. b deg from REFERENCE`."""
    if not check_angle(spec.angles, "a normal's range", sink):
        return None
    low, high = spec.angles.si
    if not 0 <= low <= high <= 180:
        sink.error(spec.angles.pos, f"a normal's range must satisfy 0 <= low <= high <= 180 "
                   f"deg; got {low:g} .. {high:g}")
        return None
    if spec.reference.name not in vocab.NORMAL_REFERENCES:
        sink.error(spec.reference.pos, unknown_name("normal reference", spec.reference.name,
                                                    vocab.NORMAL_REFERENCES))
        return None
    return NormalDef("range", tolerance, (low, high), spec.reference.name)
