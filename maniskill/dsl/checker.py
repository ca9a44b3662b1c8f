"""Semantic checks over all parsed sources, building the `SkillLibrary`.

Every problem becomes a `Diagnostic` at the offending name; all of them are
collected (no stop at the first) and raised together as `DslDiagnostics`.
Checks: duplicate names; unknown predicates, classes, primitives, parameters,
roles, modes, dimensions and skills (with "did you mean"); values outside the
closed lists of `vocabulary` and `primitive_catalog`; anchors naming keypoints
their contract lacks; rule arity and roles; cycles between rules; contracts of
skills that do not exist; atomic skills without a contract.

Each check has its module; `check_sources` runs them in order into one
`DiagnosticSink`: the declarations (`declaration_index`), the class tables
(`class_table_check`), the predicates (`predicate_check`), the atomic skills
(`skill_check`), the contracts left over (`contract_check`), the rules
(`meta_check`, `verb_check`) and, when all of that is clean, each rule's steps
(`decomposition_check`, `needs_check`).
"""

from collections.abc import Mapping, Sequence

from maniskill.dsl import ast
from maniskill.dsl.class_table_check import check_offset_classes, check_tolerance_classes
from maniskill.dsl.contract_check import check_orphan_contracts
from maniskill.dsl.declaration_index import index_declarations
from maniskill.dsl.decomposition_check import check_decomposition
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.meta_check import MetaSkillChecker
from maniskill.dsl.needs_check import check_needs
from maniskill.dsl.predicate_check import check_predicates
from maniskill.dsl.rule_expansion import expand_rule, expand_rule_positioned
from maniskill.dsl.skill_check import AtomicSkillChecker
from maniskill.dsl.verb_check import check_verb_owners
from maniskill.library import MetaSkillDef, SkillLibrary


def check_sources(
    files: Sequence[ast.SourceFile], source_lines: Mapping[str, list[str]] | None = None
) -> SkillLibrary:
    """Checks parsed sources together and builds the library.

    Raises:
        DslDiagnostics: every semantic problem, each at its position.
    """
    sink = DiagnosticSink()
    index = index_declarations(files, sink)
    offsets = check_offset_classes(index.offsets, sink)
    tolerances = check_tolerance_classes(index.tolerances, sink)
    predicates = check_predicates(index.predicates, sink)
    atomic = AtomicSkillChecker(index, predicates, sink).check_all()
    check_orphan_contracts(index, sink)
    rule_checker = MetaSkillChecker(index, sink)
    rules = rule_checker.check_all()
    bodies = {name: rule.calls for name, rule in rules.items()}
    on_cycle = rule_checker.check_cycles(bodies)
    check_verb_owners(files, sink)
    arms = {name: rule_checker.arms(decl) for name, decl in index.meta.items()}
    complete = all(c.skill in atomic or c.skill in bodies for b in bodies.values() for c in b)
    if sink.clean and complete:
        for name in sorted(set(bodies) - on_cycle):
            steps = expand_rule_positioned(index.meta[name], bodies, atomic)
            sink.report(check_decomposition(name, arms[name], steps, atomic, predicates))
            sink.report(check_needs(name, [c for c, _ in steps], atomic))
    sink.raise_if_any(source_lines)
    meta = {
        name: MetaSkillDef(name, rules[name].roles, rules[name].verbs, bodies[name],
                           expand_rule(name, bodies, atomic), arms[name])
        for name in sorted(set(bodies) - on_cycle)
    }
    return SkillLibrary(
        predicates=dict(sorted(predicates.items())),
        offset_classes=offsets,
        tolerance_classes=tolerances,
        atomic=dict(sorted(atomic.items())),
        meta=meta,
        sources=tuple(f.path for f in files),
    )
