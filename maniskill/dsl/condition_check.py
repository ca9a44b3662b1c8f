"""Checks of a skill's pre- and post-conditions: a declared predicate, its arity, the
skill's roles as arguments and, for a condition of one mode, one of the skill's modes."""

from collections.abc import Mapping

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.name_lookup import look_up
from maniskill.dsl.skill_scope import SkillScope
from maniskill.library import ConditionDef, unknown_name


def check_conditions(f: ast.SkillField | None, scope: SkillScope,
                     predicates: Mapping[str, ast.PredicateDecl], sink: DiagnosticSink
                     ) -> tuple[ConditionDef, ...]:
    """The valid conditions of a `pre:` or `post:` field (none without one)."""
    if f is None:
        return ()
    out: list[ConditionDef] = []
    for cond in f.values:
        assert isinstance(cond, ast.Condition)
        checked = _condition(cond, scope, predicates, sink)
        if checked is not None:
            out.append(checked)
    return tuple(out)


def _condition(cond: ast.Condition, scope: SkillScope,
               predicates: Mapping[str, ast.PredicateDecl], sink: DiagnosticSink
               ) -> ConditionDef | None:
    decl = look_up(predicates, cond.predicate, "predicate", sink)
    if decl is None:
        return None
    if len(cond.args) != len(decl.params):
        sink.error(cond.predicate.pos, f"predicate {decl.name.name!r} takes "
                   f"{len(decl.params)} argument{'s' if len(decl.params) != 1 else ''} "
                   f"({', '.join(p.name for p in decl.params)}), got {len(cond.args)}")
        return None
    bad = [a for a in cond.args if a.name not in scope.roles]
    for arg in bad:
        sink.error(arg.pos, f"{arg.name!r} is not a role of {scope.skill!r}; its roles: "
                   f"{scope.roles_listed()}")
    if cond.mode is not None and cond.mode.name not in scope.modes:
        sink.error(cond.mode.pos, unknown_name("mode", cond.mode.name, scope.modes,
                                               f"of {scope.skill!r}"))
        return None
    if bad:
        return None
    return ConditionDef(cond.predicate.name, tuple(a.name for a in cond.args), cond.negated,
                        cond.mode.name if cond.mode else None)
