"""Checks of meta skills (decomposition rules): roles, calls of known skills, verbs, arms
and cycles between rules.

Each call is checked by `call_check`; a rule with a problem in any call is left out.
"""

from dataclasses import dataclass

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.call_check import check_call
from maniskill.dsl.declaration_index import DeclarationIndex
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.field_check import index_fields
from maniskill.dsl.name_lookup import look_up
from maniskill.dsl.role_check import check_roles
from maniskill.dsl.rule_expansion import RuleBodies
from maniskill.dsl.verb_check import read_verbs
from maniskill.library import CallDef, RoleDef, unknown_name


@dataclass(frozen=True)
class CheckedRule:
    """A meta skill without a problem: its roles, its calls and its verbs."""

    roles: tuple[RoleDef, ...]
    calls: tuple[CallDef, ...]
    verbs: tuple[str, ...]


@dataclass(frozen=True)
class MetaSkillChecker:
    """Checks meta skills against the skills of `index`, reporting to `sink`."""

    index: DeclarationIndex
    sink: DiagnosticSink

    def check_all(self) -> dict[str, CheckedRule]:
        """Every meta skill without a problem, in source order."""
        return {name: rule for name, decl in self.index.meta.items()
                if (rule := self.check(decl)) is not None}

    def check(self, meta: ast.MetaSkill) -> CheckedRule | None:
        """The rule, or None if it has a problem (all of them go to the sink)."""
        roles = check_roles(meta.roles, meta.name.name, self.sink)
        by_name = {r.name: r for r in roles}
        if not meta.body:
            self.sink.error(meta.name.pos, f"meta skill {meta.name.name!r} has an empty rule")
            return None
        calls: list[CallDef] = []
        ok = True
        for call in meta.body:
            callee = look_up(self.index.skills, call.skill, "skill", self.sink)
            if callee is None:
                ok = False
                continue
            checked = check_call(call, callee, by_name, meta.name.name, self.sink)
            if checked is None:
                ok = False
            else:
                calls.append(checked)
        if not ok:
            return None
        index_fields(meta.fields, (), f"meta skill {meta.name.name!r}", "", meta.pos,
                     self.sink)
        verbs = read_verbs(ast.SkillField("verbs", meta.verbs, pos=meta.verbs_pos), self.sink)
        return CheckedRule(roles, tuple(calls), verbs)

    def arms(self, meta: ast.MetaSkill) -> str:
        """How many arms the rule may use: its `arms:` value, `single` when not given or
        not one of `vocabulary.ARM_USES` (which is reported)."""
        if meta.arms is None:
            return "single"
        if meta.arms.name not in vocab.ARM_USES:
            self.sink.error(meta.arms.pos, unknown_name("arms value", meta.arms.name,
                                                        vocab.ARM_USES))
            return "single"
        return meta.arms.name

    def check_cycles(self, bodies: RuleBodies) -> set[str]:
        """Reports each cycle once, at the call that closes it; returns the skills on
        cycles."""
        metas = self.index.meta
        on_cycle: set[str] = set()
        state: dict[str, int] = {}  # 1 visiting, 2 done

        def visit(name: str, path: list[str]) -> None:
            state[name] = 1
            for index, call in enumerate(bodies.get(name, ())):
                if call.skill not in metas:
                    continue
                if state.get(call.skill) == 1:
                    cycle = [*path[path.index(call.skill):], call.skill]
                    on_cycle.update(cycle)
                    self.sink.error(metas[name].body[index].skill.pos,
                                    f"cycle between rules: {' -> '.join(cycle)}")
                elif call.skill not in state:
                    visit(call.skill, [*path, call.skill])
            state[name] = 2

        for name in sorted(metas):
            if name not in state:
                visit(name, [name])
        return on_cycle
