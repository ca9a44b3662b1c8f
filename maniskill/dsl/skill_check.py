"""Checks of atomic skills: header fields, conditions, contract, stages and needs, and
that the stages do what the contact mode and post-conditions say.

Each part has its own check (`role_check`, `condition_check`, `contract_check`,
`stage_check`, `need_declaration_check`, `skill_effects_check`); this one reads the
header fields and puts the parts together into an `AtomicSkillDef`.
"""

from collections.abc import Mapping
from dataclasses import dataclass

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.condition_check import check_conditions
from maniskill.dsl.contract_check import check_contract
from maniskill.dsl.declaration_index import DeclarationIndex
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.field_check import index_fields
from maniskill.dsl.need_declaration_check import check_need_declarations
from maniskill.dsl.role_check import check_roles
from maniskill.dsl.skill_effects_check import check_skill_effects
from maniskill.dsl.skill_scope import SkillScope
from maniskill.dsl.stage_check import StageChecker
from maniskill.dsl.verb_check import read_verbs
from maniskill.library import AtomicSkillDef, ContractDef, Predicate, StageDef, unknown_name


@dataclass(frozen=True)
class AtomicSkillChecker:
    """Checks atomic skills against the declarations of `index` and the checked
    `predicates`, reporting to `sink`."""

    index: DeclarationIndex
    predicates: Mapping[str, Predicate]
    sink: DiagnosticSink

    def check_all(self) -> dict[str, AtomicSkillDef]:
        """Every atomic skill without a problem, in source order."""
        return {name: skill for name, decl in self.index.atomic.items()
                if (skill := self.check(decl)) is not None}

    def check(self, skill: ast.AtomicSkill) -> AtomicSkillDef | None:
        """The skill, or None if it has a problem (all of them go to the sink)."""
        name = skill.name.name
        roles = check_roles(skill.roles, name, self.sink)
        _, fields = index_fields(skill.fields, vocab.REQUIRED_SKILL_FIELDS, f"skill {name!r}",
                                 f"atomic skill {name!r}", skill.name.pos, self.sink)
        contact = self._choice(fields.get("contact"), vocab.CONTACT_MODES, "contact mode")
        arms = self._choice(fields.get("arms"), vocab.ARM_USES, "arms value")
        modes = self._modes(fields.get("modes"), name)
        verbs = read_verbs(fields.get("verbs"), self.sink)
        scope = SkillScope(name, tuple(r.name for r in roles), modes,
                           self.index.contracts.get(name))
        pre = check_conditions(fields.get("pre"), scope, self.index.predicates, self.sink)
        post = check_conditions(fields.get("post"), scope, self.index.predicates, self.sink)
        contract = self._contract(skill, scope)
        stages = self._stages(skill, scope)
        if contact is None or arms is None or contract is None:
            return None
        needs = check_need_declarations(skill.needs, scope, self.sink)
        checked = AtomicSkillDef(name, roles, contact, arms, modes, verbs, pre, post, stages,
                                 contract, needs)
        if len(stages) == len(skill.stages) and all(
            c.predicate in self.predicates for c in (*pre, *post)
        ):
            contact_field, post_field = fields["contact"], fields.get("post")
            self.sink.report(check_skill_effects(checked, self.predicates, contact_field.pos,
                                                 (post_field or contact_field).pos))
        return checked

    def _choice(self, f: ast.SkillField | None, choices: tuple[str, ...], what: str
                ) -> str | None:
        """The one value of field `f`, one of `choices` (None: no field, or not one)."""
        if f is None:
            return None
        value = f.values[0]
        assert isinstance(value, ast.Ident)
        if value.name not in choices:
            self.sink.error(value.pos, unknown_name(what, value.name, choices))
            return None
        return value.name

    def _modes(self, f: ast.SkillField | None, skill: str) -> tuple[str, ...]:
        """The modes of a `modes:` field, each once and none a role name."""
        if f is None:
            return ()
        out: list[str] = []
        for value in f.values:
            assert isinstance(value, ast.Ident)
            if value.name in vocab.ROLES:
                self.sink.error(value.pos, f"mode {value.name!r} of {skill!r} is a role name; "
                                "rename it")
            elif value.name in out:
                self.sink.error(value.pos, f"duplicate mode {value.name!r} of {skill!r}")
            else:
                out.append(value.name)
        return tuple(out)

    def _contract(self, skill: ast.AtomicSkill, scope: SkillScope) -> ContractDef | None:
        """The skill's checked contract; a skill without one is reported."""
        if scope.contract is None:
            self.sink.error(skill.name.pos, f"atomic skill {scope.skill!r} has no contract; "
                            f"add 'contract {scope.skill} {{ ... }}' to a .contract file")
            return None
        return check_contract(scope.contract, scope.roles, self.sink)

    def _stages(self, skill: ast.AtomicSkill, scope: SkillScope) -> tuple[StageDef, ...]:
        """The stages without a problem, each name once; a skill without any is reported."""
        if not skill.stages:
            self.sink.error(skill.name.pos, f"atomic skill {scope.skill!r} has no stages")
        stage_checker = StageChecker(self.index, self.sink)
        stages: list[StageDef] = []
        seen: dict[str, ast.Stage] = {}
        for stage in skill.stages:
            if stage.name.name in seen:
                self.sink.error(stage.name.pos, f"duplicate stage {stage.name.name!r} in skill "
                                f"{scope.skill!r} (first at {seen[stage.name.name].pos})")
                continue
            seen[stage.name.name] = stage
            checked = stage_checker.check(stage, scope)
            if checked is not None:
                stages.append(checked)
        return tuple(stages)
