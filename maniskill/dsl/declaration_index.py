"""The declarations of all sources by kind and name, each in the right kind of file.

`index_declarations` reports a declaration in the wrong kind of file (a contract in a
`.skill` file, anything else in a `.contract` file) and a second declaration of a name
(which then is left out: the first one counts).
"""

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TypeVar

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink

_D = TypeVar("_D", bound=ast.Declaration)


@dataclass(frozen=True)
class DeclarationIndex:
    """The first declaration of each name, by kind, in source order; contracts by the
    skill they are for."""

    predicates: Mapping[str, ast.PredicateDecl]
    offsets: Mapping[str, ast.OffsetClass]
    tolerances: Mapping[str, ast.ToleranceClass]
    skills: Mapping[str, ast.AtomicSkill | ast.MetaSkill]
    contracts: Mapping[str, ast.Contract]
    #: The skills of `skills` that are atomic, and those that are meta skills (rules).
    atomic: Mapping[str, ast.AtomicSkill]
    meta: Mapping[str, ast.MetaSkill]


def index_declarations(files: Sequence[ast.SourceFile], sink: DiagnosticSink
                       ) -> DeclarationIndex:
    """Every declaration of `files` by kind; misplaced and duplicate ones go to `sink`."""
    predicates: dict[str, ast.PredicateDecl] = {}
    offsets: dict[str, ast.OffsetClass] = {}
    tolerances: dict[str, ast.ToleranceClass] = {}
    skills: dict[str, ast.AtomicSkill | ast.MetaSkill] = {}
    contracts: dict[str, ast.Contract] = {}
    for file in files:
        suffix = "." + file.path.rsplit(".", 1)[-1] if "." in file.path else ""
        for decl in file.declarations:
            _check_placement(decl, suffix, sink)
            match decl:
                case ast.PredicateDecl():
                    _register(predicates, decl.name, decl, "predicate", sink)
                case ast.OffsetClass():
                    _register(offsets, decl.name, decl, "offset class", sink)
                case ast.ToleranceClass():
                    _register(tolerances, decl.name, decl, "tolerance class", sink)
                case ast.AtomicSkill() | ast.MetaSkill():
                    _register(skills, decl.name, decl, "skill", sink)
                case ast.Contract():
                    _register(contracts, decl.skill, decl, "contract for skill", sink)
    atomic = {n: d for n, d in skills.items() if isinstance(d, ast.AtomicSkill)}
    meta = {n: d for n, d in skills.items() if isinstance(d, ast.MetaSkill)}
    return DeclarationIndex(predicates, offsets, tolerances, skills, contracts, atomic, meta)


def _check_placement(decl: ast.Declaration, suffix: str, sink: DiagnosticSink) -> None:
    is_contract = isinstance(decl, ast.Contract)
    if suffix == ".skill" and is_contract:
        sink.error(decl.pos, "a contract belongs in a .contract file, not a .skill file")
    elif suffix == ".contract" and not is_contract:
        sink.error(decl.pos, "a .contract file holds only contracts; move this to a .skill file")


def _register(table: dict[str, _D], name: ast.Ident, decl: _D, kind: str,
              sink: DiagnosticSink) -> None:
    first = table.get(name.name)
    if first is not None:
        sink.error(name.pos, f"duplicate {kind} {name.name!r} (first declared at {first.pos})")
        return
    table[name.name] = decl
