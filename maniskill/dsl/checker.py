"""Semantic checks over all parsed sources, building the `SkillLibrary`.

Every problem becomes a `Diagnostic` at the offending name; all of them are
collected (no stop at the first) and raised together as `DslDiagnostics`.
Checks: duplicate names; unknown predicates, classes, primitives, parameters,
roles, modes, dimensions and skills (with "did you mean"); values outside the
closed lists of `vocabulary` and `primitive_catalog`; anchors naming keypoints
their contract lacks; rule arity and roles; cycles between rules; contracts of
skills that do not exist; atomic skills without a contract.
"""

import difflib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TypeVar

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.decomposition_check import check_decomposition
from maniskill.dsl.diagnostics import Diagnostic, DslDiagnostics
from maniskill.dsl.needs_check import check_needs
from maniskill.dsl.primitive_catalog import (
    PRIMITIVES,
    QUANTITY_BOUNDS,
    SYMBOLS,
    OffsetUse,
    ParamKind,
)
from maniskill.dsl.skill_effects_check import check_skill_effects
from maniskill.dsl.source_pos import SourcePos
from maniskill.library import (
    BLANK,
    AtomicSkillDef,
    Blank,
    CallDef,
    ConditionDef,
    ContractDef,
    KeypointDef,
    MetaSkillDef,
    NeedDef,
    NormalDef,
    OffsetClass,
    Predicate,
    PrimitiveArgValue,
    QuantityArg,
    RoleDef,
    ScaleRef,
    SkillLibrary,
    StageDef,
    SymbolArg,
    ToleranceClass,
    unknown_name,
)

_D = TypeVar("_D", bound=ast.Declaration)


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def _where(pos: SourcePos) -> str:
    return f"{pos.path}:{pos.line}:{pos.col}"


@dataclass
class _Checker:
    files: Sequence[ast.SourceFile]
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def error(self, pos: SourcePos, message: str) -> None:
        self.diagnostics.append(Diagnostic(pos, message))

    # ---- collecting declarations ---------------------------------------------------
    def collect(self) -> None:
        self.predicates: dict[str, ast.PredicateDecl] = {}
        self.offsets: dict[str, ast.OffsetClass] = {}
        self.tolerances: dict[str, ast.ToleranceClass] = {}
        self.skills: dict[str, ast.AtomicSkill | ast.MetaSkill] = {}
        self.contracts: dict[str, ast.Contract] = {}
        for file in self.files:
            suffix = "." + file.path.rsplit(".", 1)[-1] if "." in file.path else ""
            for decl in file.declarations:
                self._check_placement(decl, suffix)
                match decl:
                    case ast.PredicateDecl():
                        self._register(self.predicates, decl.name, decl, "predicate")
                    case ast.OffsetClass():
                        self._register(self.offsets, decl.name, decl, "offset class")
                    case ast.ToleranceClass():
                        self._register(self.tolerances, decl.name, decl, "tolerance class")
                    case ast.AtomicSkill() | ast.MetaSkill():
                        self._register(self.skills, decl.name, decl, "skill")
                    case ast.Contract():
                        self._register(self.contracts, decl.skill, decl, "contract for skill")

    def _check_placement(self, decl: ast.Declaration, suffix: str) -> None:
        is_contract = isinstance(decl, ast.Contract)
        if suffix == ".skill" and is_contract:
            self.error(decl.pos, "a contract belongs in a .contract file, not a .skill file")
        elif suffix == ".contract" and not is_contract:
            self.error(
                decl.pos, "a .contract file holds only contracts; move this to a .skill file"
            )

    def _register(self, table: dict[str, _D], name: ast.Ident, decl: _D, kind: str) -> None:
        first = table.get(name.name)
        if first is not None:
            self.error(
                name.pos,
                f"duplicate {kind} {name.name!r} (first declared at {_where(first.pos)})",
            )
            return
        table[name.name] = decl

    # ---- class tables ----------------------------------------------------------------
    def _length(self, q: ast.Quantity | ast.QuantityRange, what: str) -> bool:
        if q.unit not in vocab.LENGTH_UNITS:
            self.error(
                q.pos,
                f"{what} must be a length; unit {q.unit!r} is not one of "
                f"{', '.join(vocab.LENGTH_UNITS)}",
            )
            return False
        return True

    def _angle(self, q: ast.Quantity | ast.QuantityRange, what: str) -> bool:
        if q.unit not in vocab.ANGLE_UNITS:
            self.error(
                q.pos,
                f"{what} must be an angle; unit {q.unit!r} is not one of "
                f"{', '.join(vocab.ANGLE_UNITS)}",
            )
            return False
        return True

    def _ordered(self, low: float, high: float, pos: SourcePos, what: str) -> None:
        if low < 0 or high < low:
            self.error(pos, f"{what} must satisfy 0 <= low <= high; got {low:g} .. {high:g}")

    def check_classes(self) -> tuple[dict[str, OffsetClass], dict[str, ToleranceClass]]:
        offsets: dict[str, OffsetClass] = {}
        for name, decl in self.offsets.items():
            self._ordered(decl.fraction_low, decl.fraction_high, decl.pos, "an offset fraction")
            ok = self._length(decl.floor, "floor") & self._length(decl.ceiling, "ceiling")
            if ok and not 0 <= decl.floor.si <= decl.ceiling.si:
                self.error(
                    decl.floor.pos,
                    f"floor must satisfy 0 <= floor <= ceiling; got {decl.floor.si:g} m "
                    f"and {decl.ceiling.si:g} m",
                )
            if ok:
                offsets[name] = OffsetClass(
                    name,
                    (decl.fraction_low, decl.fraction_high),
                    decl.floor.si,
                    decl.ceiling.si,
                )
        tolerances: dict[str, ToleranceClass] = {}
        for name, tol in self.tolerances.items():
            ok = self._length(tol.position, "position tolerance") & self._angle(
                tol.orientation, "orientation tolerance"
            )
            self._ordered(tol.position.low, tol.position.high, tol.position.pos, "a position range")
            self._ordered(
                tol.orientation.low, tol.orientation.high, tol.orientation.pos, "an angle range"
            )
            if ok:
                tolerances[name] = ToleranceClass(name, tol.position.si, tol.orientation.si)
        return offsets, tolerances

    # ---- predicates --------------------------------------------------------------------
    def check_predicates(self) -> dict[str, Predicate]:
        out: dict[str, Predicate] = {}
        for name, decl in self.predicates.items():
            seen: set[str] = set()
            for param in decl.params:
                if param.name in seen:
                    self.error(
                        param.pos, f"duplicate parameter {param.name!r} of predicate {name!r}"
                    )
                seen.add(param.name)
            params = tuple(p.name for p in decl.params)
            symbolic = self._meaning(decl, params)
            if symbolic is not None:
                out[name] = Predicate(name, params, decl.meaning, *symbolic)
        return out

    def _meaning(self, decl: ast.PredicateDecl, params: tuple[str, ...]
                 ) -> tuple[str, str | None] | None:
        """(meaning, subject) of `= holds(x)`, `= pins(x)`, `= sensed`; None if wrong."""
        name = decl.name.name
        if decl.symbolic is None:
            self.error(decl.name.pos, f"predicate {name!r} has no meaning over the execution "
                       "state; end it with '= holds(PARAM)', '= holds(nothing)', "
                       "'= pins(PARAM)' or '= sensed'")
            return None
        word, arg = decl.symbolic.name, decl.symbolic.arg
        if word.name not in vocab.PREDICATE_MEANINGS:
            self.error(word.pos, unknown_name("predicate meaning", word.name,
                                              vocab.PREDICATE_MEANINGS))
            return None
        if word.name == "sensed":
            if arg is not None:
                self.error(arg.pos, "'sensed' takes no argument")
                return None
            return "sensed", None
        allowed = [*params, vocab.NOTHING] if word.name == "holds" else list(params)
        if arg is None or arg.name not in allowed:
            given = "nothing" if arg is None else repr(arg.name)
            self.error((arg or word).pos, f"{word.name}(...) of predicate {name!r} names "
                       f"{given}; it takes one of: {', '.join(allowed) or 'no parameter'}")
            return None
        return word.name, arg.name

    # ---- roles -----------------------------------------------------------------------------
    def check_roles(self, roles: tuple[ast.Role, ...], owner: str) -> tuple[RoleDef, ...]:
        out: list[RoleDef] = []
        seen: set[str] = set()
        for role in roles:
            if role.name.name not in vocab.ROLES:
                self.error(role.name.pos, unknown_name("role", role.name.name, vocab.ROLES))
                continue
            if role.name.name in seen:
                self.error(role.name.pos, f"duplicate role {role.name.name!r} of {owner!r}")
                continue
            seen.add(role.name.name)
            out.append(RoleDef(role.name.name, role.optional))
        return tuple(out)

    # ---- atomic skills ----------------------------------------------------------------------
    def check_atomic(self, skill: ast.AtomicSkill) -> AtomicSkillDef | None:
        name = skill.name.name
        roles = self.check_roles(skill.roles, name)
        role_names = tuple(r.name for r in roles)
        fields: dict[str, ast.SkillField] = {}
        for f in skill.fields:
            if f.key in fields:
                self.error(
                    f.pos,
                    f"duplicate field {f.key!r} in skill {name!r} "
                    f"(first at {_where(fields[f.key].pos)})",
                )
                continue
            fields[f.key] = f
        for key in vocab.REQUIRED_SKILL_FIELDS:
            if key not in fields:
                self.error(skill.name.pos, f"atomic skill {name!r} has no {key!r} field")
        contact = self._choice(fields.get("contact"), vocab.CONTACT_MODES, "contact mode")
        arms = self._choice(fields.get("arms"), vocab.ARM_USES, "arms value")
        modes = self._modes(fields.get("modes"), name)
        verbs = self._verbs(fields.get("verbs"))
        pre = self._conditions(fields.get("pre"), role_names, name, modes)
        post = self._conditions(fields.get("post"), role_names, name, modes)
        contract_decl = self.contracts.get(name)
        contract = self.check_contract(contract_decl, role_names) if contract_decl else None
        if contract_decl is None:
            self.error(
                skill.name.pos,
                f"atomic skill {name!r} has no contract; add 'contract {name} {{ ... }}' "
                "to a .contract file",
            )
        if not skill.stages:
            self.error(skill.name.pos, f"atomic skill {name!r} has no stages")
        stages: list[StageDef] = []
        seen: dict[str, ast.Stage] = {}
        for stage in skill.stages:
            if stage.name.name in seen:
                self.error(
                    stage.name.pos,
                    f"duplicate stage {stage.name.name!r} in skill {name!r} "
                    f"(first at {_where(seen[stage.name.name].pos)})",
                )
                continue
            seen[stage.name.name] = stage
            checked = self.check_stage(stage, name, role_names, modes, contract_decl)
            if checked is not None:
                stages.append(checked)
        if contact is None or arms is None or contract is None:
            return None
        needs = self._needs(skill, role_names, modes)
        checked_skill = AtomicSkillDef(
            name, roles, contact, arms, modes, verbs, pre, post, tuple(stages), contract, needs
        )
        known = self.checked_predicates
        if len(stages) == len(skill.stages) and all(
            c.predicate in known for c in (*pre, *post)
        ):
            contact_field, post_field = fields["contact"], fields.get("post")
            for pos, message in check_skill_effects(
                checked_skill, known, contact_field.pos,
                (post_field or contact_field).pos,
            ):
                self.error(pos, message)
        return checked_skill

    def _needs(self, skill: ast.AtomicSkill, roles: tuple[str, ...], modes: tuple[str, ...]
               ) -> tuple[NeedDef, ...]:
        out: list[NeedDef] = []
        seen: dict[str, ast.Need] = {}
        for need in skill.needs:
            label = f"need {need.name.name!r} of {skill.name.name!r}"
            if need.name.name in seen:
                self.error(need.name.pos, f"duplicate {label} (first at "
                           f"{_where(seen[need.name.name].pos)})")
                continue
            seen[need.name.name] = need
            ok = True
            if need.mode is not None and need.mode.name not in modes:
                self.error(need.mode.pos, unknown_name("mode", need.mode.name, modes,
                                                       f"of {skill.name.name!r}"))
                ok = False
            if need.role.name not in roles:
                self.error(need.role.pos, f"{label} is on {need.role.name!r}, which is not a "
                           f"role of {skill.name.name!r} ({', '.join(roles) or 'none'})")
                ok = False
            normal: str | None = None
            part: str | None = None
            keypoints: dict[str, str] = {}
            for item in need.items:
                if item.key == "normal":
                    assert isinstance(item.value, ast.Ident)
                    if normal is not None:
                        self.error(item.pos, f"{label} has two normals")
                        ok = False
                    elif item.value.name not in vocab.NORMAL_NAMES:
                        self.error(item.value.pos, unknown_name("normal", item.value.name,
                                                                vocab.NORMAL_NAMES))
                        ok = False
                    normal = item.value.name
                elif item.key == "part":
                    assert isinstance(item.value, str)
                    part = item.value
                else:
                    assert item.name is not None and isinstance(item.value, str)
                    if item.name.name in keypoints:
                        self.error(item.name.pos, f"{label} describes keypoint "
                                   f"{item.name.name!r} twice")
                        ok = False
                    keypoints[item.name.name] = item.value
            if not need.items:
                self.error(need.name.pos, f"{label} asks for nothing; give a normal or a "
                           "keypoint")
                ok = False
            if ok:
                out.append(NeedDef(skill.name.name, need.name.name,
                                   need.mode.name if need.mode else None, need.role.name,
                                   need.why, normal, tuple(keypoints.items()), part,
                                   pos=need.pos))
        return tuple(out)

    def _choice(self, f: ast.SkillField | None, choices: tuple[str, ...], what: str) -> str | None:
        if f is None:
            return None
        value = f.values[0]
        assert isinstance(value, ast.Ident)
        if value.name not in choices:
            self.error(value.pos, unknown_name(what, value.name, choices))
            return None
        return value.name

    def _modes(self, f: ast.SkillField | None, skill: str) -> tuple[str, ...]:
        if f is None:
            return ()
        out: list[str] = []
        for value in f.values:
            assert isinstance(value, ast.Ident)
            if value.name in vocab.ROLES:
                self.error(value.pos, f"mode {value.name!r} of {skill!r} is a role name; rename it")
            elif value.name in out:
                self.error(value.pos, f"duplicate mode {value.name!r} of {skill!r}")
            else:
                out.append(value.name)
        return tuple(out)

    def _verbs(self, f: ast.SkillField | None) -> tuple[str, ...]:
        if f is None:
            return ()
        out: list[str] = []
        for value in f.values:
            text = " ".join(str(value).lower().split())
            if not text:
                self.error(f.pos, "a verb must not be empty")
            elif text not in out:
                out.append(text)
        return tuple(out)

    def _conditions(
        self, f: ast.SkillField | None, roles: tuple[str, ...], skill: str,
        modes: tuple[str, ...] = (),
    ) -> tuple[ConditionDef, ...]:
        if f is None:
            return ()
        out: list[ConditionDef] = []
        for cond in f.values:
            assert isinstance(cond, ast.Condition)
            decl = self.predicates.get(cond.predicate.name)
            if decl is None:
                self.error(
                    cond.predicate.pos,
                    unknown_name("predicate", cond.predicate.name, sorted(self.predicates)),
                )
                continue
            if len(cond.args) != len(decl.params):
                self.error(
                    cond.predicate.pos,
                    f"predicate {decl.name.name!r} takes {len(decl.params)} argument"
                    f"{'s' if len(decl.params) != 1 else ''} "
                    f"({', '.join(p.name for p in decl.params)}), got {len(cond.args)}",
                )
                continue
            bad = [a for a in cond.args if a.name not in roles]
            for arg in bad:
                self.error(
                    arg.pos,
                    f"{arg.name!r} is not a role of {skill!r}; its roles: "
                    f"{', '.join(roles) if roles else 'none'}",
                )
            if cond.mode is not None and cond.mode.name not in modes:
                self.error(cond.mode.pos, unknown_name("mode", cond.mode.name, modes,
                                                       f"of {skill!r}"))
                continue
            if not bad:
                out.append(
                    ConditionDef(
                        cond.predicate.name, tuple(a.name for a in cond.args), cond.negated,
                        cond.mode.name if cond.mode else None,
                    )
                )
        return tuple(out)

    # ---- stages ------------------------------------------------------------------------------
    def check_stage(
        self,
        stage: ast.Stage,
        skill: str,
        roles: tuple[str, ...],
        modes: tuple[str, ...],
        contract: ast.Contract | None,
    ) -> StageDef | None:
        label = f"stage {stage.name.name!r} of {skill!r}"
        ok = True
        if stage.mode is not None and stage.mode.name not in modes:
            self.error(
                stage.mode.pos,
                unknown_name("mode", stage.mode.name, modes, f"of {skill!r}"),
            )
            ok = False
        fields: dict[str, ast.StageField] = {}
        for f in stage.fields:
            if f.key in fields:
                self.error(
                    f.pos,
                    f"duplicate field {f.key!r} in {label} (first at {_where(fields[f.key].pos)})",
                )
                ok = False
                continue
            fields[f.key] = f
        for key in vocab.REQUIRED_STAGE_FIELDS:
            if key not in fields:
                self.error(stage.name.pos, f"{label} has no {key!r} field")
                ok = False
        primitive_field = fields.get("primitive")
        primitive_name: str | None = None
        args: tuple[tuple[str, PrimitiveArgValue], ...] = ()
        if primitive_field is not None:
            call = primitive_field.value
            assert isinstance(call, ast.PrimitiveCall)
            checked = self._primitive(call, roles, contract, skill)
            if checked is None:
                ok = False
            else:
                primitive_name, args = checked
        offset_ok, offset_class, scale = self._offset(
            fields.get("offset"), primitive_name, roles, stage.name.pos
        )
        ok = ok and offset_ok
        tolerance = self._tolerance(fields.get("tolerance"))
        gripper = "keep"
        gripper_field = fields.get("gripper")
        if gripper_field is not None:
            value = gripper_field.value
            assert isinstance(value, ast.Ident)
            if value.name not in vocab.GRIPPER_ACTIONS:
                self.error(
                    value.pos, unknown_name("gripper action", value.name, vocab.GRIPPER_ACTIONS)
                )
                ok = False
            gripper = value.name
        touches: str | None = None
        touches_field = fields.get("touches")
        if touches_field is not None:
            value = touches_field.value
            assert isinstance(value, ast.Ident)
            if value.name not in (*roles, vocab.NOTHING):
                self.error(value.pos, f"{label} touches {value.name!r}, which is not a role "
                           f"of {skill!r} ({', '.join(roles) or 'none'}) nor 'nothing'")
                ok = False
            touches = value.name
        if not ok or primitive_name is None or tolerance is None:
            return None
        return StageDef(
            stage.name.name,
            stage.mode.name if stage.mode else None,
            primitive_name,
            args,
            offset_class,
            scale,
            tolerance,
            gripper,
            pos=stage.pos,
            touches=touches,
        )

    def _primitive(
        self,
        call: ast.PrimitiveCall,
        roles: tuple[str, ...],
        contract: ast.Contract | None,
        skill: str,
    ) -> tuple[str, tuple[tuple[str, PrimitiveArgValue], ...]] | None:
        primitive = PRIMITIVES.get(call.name.name)
        if primitive is None:
            self.error(
                call.name.pos, unknown_name("stage primitive", call.name.name, sorted(PRIMITIVES))
            )
            return None
        ok = True
        given: dict[str, ast.PrimitiveArg] = {}
        for arg in call.args:
            kind = primitive.param(arg.name.name)
            if kind is None:
                self.error(
                    arg.name.pos,
                    unknown_name(
                        "parameter",
                        arg.name.name,
                        [p for p, _ in primitive.params],
                        f"of {primitive.name!r}",
                    ),
                )
                ok = False
            elif arg.name.name in given:
                self.error(arg.name.pos, f"parameter {arg.name.name!r} given twice")
                ok = False
            else:
                given[arg.name.name] = arg
        values: list[tuple[str, PrimitiveArgValue]] = []
        for param, kind in primitive.params:
            if param not in given:
                self.error(
                    call.name.pos,
                    f"primitive {primitive.name!r} needs parameter {param!r} ({kind.value})",
                )
                ok = False
                continue
            value = self._arg_value(given[param], kind, roles, contract, skill)
            if value is None:
                ok = False
            else:
                values.append((param, value))
        return (primitive.name, tuple(values)) if ok else None

    def _arg_value(
        self,
        arg: ast.PrimitiveArg,
        kind: ParamKind,
        roles: tuple[str, ...],
        contract: ast.Contract | None,
        skill: str,
    ) -> PrimitiveArgValue | None:
        value = arg.value
        if isinstance(value, ast.Hole):
            return BLANK
        if kind in QUANTITY_BOUNDS:
            low, high, unit = QUANTITY_BOUNDS[kind]
            if not isinstance(value, ast.Quantity):
                self.error(
                    value.pos,
                    f"parameter {arg.name.name!r} takes a {kind.value} in {unit} "
                    f"(e.g. {high / 2:g} {unit}) or ?",
                )
                return None
            ok = (
                self._length(value, arg.name.name)
                if kind is ParamKind.LENGTH
                else self._angle(value, arg.name.name)
            )
            if not ok:
                return None
            if not low <= value.si <= high:
                self.error(
                    value.pos,
                    f"{arg.name.name} {value.si:g} {unit} is outside {low:g} .. {high:g} {unit}",
                )
                return None
            return QuantityArg(value.si, unit)
        forms = {f.name: f for f in SYMBOLS[kind]}
        if not isinstance(value, ast.Symbol):
            self.error(
                value.pos,
                f"parameter {arg.name.name!r} takes {_article(kind.value)} {kind.value}: one of "
                f"{', '.join(f.spelled(('…',) * f.keypoints) for f in SYMBOLS[kind])}",
            )
            return None
        form = forms.get(value.name.name)
        if form is None:
            self.error(value.name.pos, unknown_name(kind.value, value.name.name, list(forms)))
            return None
        if len(value.args) != form.keypoints:
            self.error(
                value.name.pos,
                f"{form.name!r} takes {form.keypoints} keypoint label"
                f"{'s' if form.keypoints != 1 else ''}, got {len(value.args)}",
            )
            return None
        if form.needs_target and "target" not in roles:
            self.error(
                value.name.pos,
                f"{form.name!r} needs a target, but {skill!r} has no 'target' role",
            )
            return None
        ok = True
        if contract is not None:
            labels = [k.label.name for k in contract.keypoints]
            for label in value.args:
                if label.name not in labels:
                    self.error(
                        label.pos,
                        f"keypoint {label.name!r} is not in the contract of {skill!r} "
                        f"({_where(contract.pos)}); its keypoints: "
                        f"{', '.join(labels) if labels else 'none'}",
                    )
                    ok = False
        return SymbolArg(form.name, tuple(a.name for a in value.args)) if ok else None

    def _offset(
        self,
        f: ast.StageField | None,
        primitive: str | None,
        roles: tuple[str, ...],
        stage_pos: SourcePos,
    ) -> tuple[bool, str | Blank | None, ScaleRef | None]:
        """(ok, the class or BLANK or None for no offset, the scale reference)."""
        use = PRIMITIVES[primitive].offset if primitive else None
        if f is not None and isinstance(f.value, ast.OffsetNone):
            # One way to say it: no offset is no field (`msf fmt` drops `offset: none`).
            self.error(f.pos, "'offset: none' says what leaving the field out says; leave "
                       "it out (msf fmt does)")
            return False, None, None
        value = f.value if f is not None else ast.OffsetNone()
        if isinstance(value, ast.OffsetNone):
            if use is OffsetUse.REQUIRED:
                self.error(
                    f.pos if f is not None else stage_pos,
                    f"primitive {primitive!r} moves by the stage's offset; give "
                    "'offset: <class> of <role>.<dimension>'",
                )
                return False, None, None
            return True, None, None
        assert isinstance(value, ast.ScaledOffset)
        ok = True
        if use is OffsetUse.NONE:
            self.error(
                value.pos,
                f"primitive {primitive!r} moves by no offset; leave the offset field out",
            )
            ok = False
        cls: str | Blank
        if isinstance(value.offset_class, ast.Hole):
            cls = BLANK
        else:
            cls = value.offset_class.name
            if cls not in self.offsets:
                self.error(
                    value.offset_class.pos,
                    unknown_name("offset class", cls, sorted(self.offsets)),
                )
                ok = False
        if value.role.name not in roles:
            self.error(
                value.role.pos,
                f"{value.role.name!r} is not a role of this skill; its roles: "
                f"{', '.join(roles) if roles else 'none'}",
            )
            ok = False
        if value.dimension.name not in vocab.DIMENSIONS:
            self.error(
                value.dimension.pos,
                unknown_name("dimension", value.dimension.name, vocab.DIMENSIONS),
            )
            ok = False
        if not ok:
            return False, None, None
        return True, cls, ScaleRef(value.role.name, value.dimension.name)

    def _tolerance(self, f: ast.StageField | None) -> str | Blank | None:
        if f is None:
            return None
        if isinstance(f.value, ast.Hole):
            return BLANK
        assert isinstance(f.value, ast.Ident)
        if f.value.name not in self.tolerances:
            self.error(
                f.value.pos,
                unknown_name("tolerance class", f.value.name, sorted(self.tolerances)),
            )
            return None
        return f.value.name

    # ---- contracts ------------------------------------------------------------------------------
    def check_orphan_contracts(self) -> None:
        for name, contract in self.contracts.items():
            skill = self.skills.get(name)
            if skill is None:
                atomic = sorted(n for n, s in self.skills.items() if isinstance(s, ast.AtomicSkill))
                self.error(
                    contract.skill.pos,
                    "contract for a skill that does not exist: "
                    + unknown_name("skill", name, atomic),
                )
            elif isinstance(skill, ast.MetaSkill):
                self.error(
                    contract.skill.pos,
                    f"contracts belong to atomic skills; {name!r} is a meta skill "
                    f"({_where(skill.pos)})",
                )

    def check_contract(self, contract: ast.Contract, roles: tuple[str, ...]) -> ContractDef | None:
        name = contract.skill.name
        ok = True
        keypoints: list[KeypointDef] = []
        seen: dict[str, ast.Keypoint] = {}
        for kp in contract.keypoints:
            if kp.label.name in seen:
                self.error(
                    kp.label.pos,
                    f"duplicate keypoint {kp.label.name!r} in contract {name!r} "
                    f"(first at {_where(seen[kp.label.name].pos)})",
                )
                ok = False
                continue
            seen[kp.label.name] = kp
            if kp.role.name not in roles:
                self.error(
                    kp.role.pos,
                    f"keypoint {kp.label.name!r} lies on {kp.role.name!r}, which is not a role "
                    f"of {name!r}; its roles: {', '.join(roles) if roles else 'none'}",
                )
                ok = False
                continue
            description = BLANK if isinstance(kp.description, ast.Hole) else kp.description
            if isinstance(description, str) and not description.strip():
                self.error(
                    kp.pos,
                    f"keypoint {kp.label.name!r} has an empty description; "
                    "write one or leave ? for the contract agent",
                )
                ok = False
            keypoints.append(KeypointDef(kp.label.name, kp.role.name, description))
        if not contract.normals:
            self.error(
                contract.skill.pos,
                f"contract {name!r} has no 'normal'; give upright, horizontal, none, "
                "an angle range (e.g. 30 .. 60 deg from world_z) or ?",
            )
            return None
        for extra in contract.normals[1:]:
            self.error(
                extra.pos,
                f"duplicate 'normal' in contract {name!r} "
                f"(first at {_where(contract.normals[0].pos)})",
            )
            ok = False
        normal = self._normal(contract.normals[0])
        if normal is None or not ok:
            return None
        return ContractDef(name, tuple(keypoints), normal)

    def _normal(self, n: ast.NormalConstraint) -> NormalDef | None:
        spec = n.spec
        tolerance: float | None = None
        if n.tolerance is not None:
            if not self._angle(n.tolerance, "a normal's tolerance"):
                return None
            tolerance = n.tolerance.si
            if not 0 <= tolerance <= 90:
                self.error(
                    n.tolerance.pos,
                    f"a normal's tolerance must be 0 .. 90 deg; got {tolerance:g} deg",
                )
                return None
        if isinstance(spec, ast.NamedNormal) and spec.name.name == "none":
            if n.tolerance is not None:
                self.error(n.tolerance.pos, "normal 'none' takes no tolerance")
                return None
            return NormalDef("none")
        if tolerance is None:
            self.error(n.pos, "this normal constraint needs a tolerance, e.g. 'tolerance 15 deg'")
            return None
        if isinstance(spec, ast.Hole):
            return NormalDef(BLANK, tolerance)
        if isinstance(spec, ast.NamedNormal):
            if spec.name.name not in vocab.NORMAL_NAMES:
                self.error(
                    spec.name.pos,
                    unknown_name(
                        "normal constraint",
                        spec.name.name,
                        [*vocab.NORMAL_NAMES, "<a> .. <b> deg from <reference>", "?"],
                    ),
                )
                return None
            return NormalDef(spec.name.name, tolerance)
        assert isinstance(spec, ast.RangeNormal)
        if not self._angle(spec.angles, "a normal's range"):
            return None
        low, high = spec.angles.si
        if not 0 <= low <= high <= 180:
            self.error(
                spec.angles.pos,
                f"a normal's range must satisfy 0 <= low <= high <= 180 "
                f"deg; got {low:g} .. {high:g}",
            )
            return None
        if spec.reference.name not in vocab.NORMAL_REFERENCES:
            self.error(
                spec.reference.pos,
                unknown_name("normal reference", spec.reference.name, vocab.NORMAL_REFERENCES),
            )
            return None
        return NormalDef("range", tolerance, (low, high), spec.reference.name)

    # ---- meta skills --------------------------------------------------------------------------
    def check_meta(
        self, meta: ast.MetaSkill
    ) -> tuple[tuple[RoleDef, ...], tuple[CallDef, ...]] | None:
        roles = self.check_roles(meta.roles, meta.name.name)
        by_name = {r.name: r for r in roles}
        calls: list[CallDef] = []
        ok = True
        if not meta.body:
            self.error(meta.name.pos, f"meta skill {meta.name.name!r} has an empty rule")
            return None
        for call in meta.body:
            callee = self.skills.get(call.skill.name)
            if callee is None:
                self.error(
                    call.skill.pos, unknown_name("skill", call.skill.name, sorted(self.skills))
                )
                ok = False
                continue
            checked = self._call(call, callee, by_name, meta.name.name)
            if checked is None:
                ok = False
            else:
                calls.append(checked)
        return (roles, tuple(calls)) if ok else None

    def _call(
        self,
        call: ast.Call,
        callee: ast.AtomicSkill | ast.MetaSkill,
        caller_roles: Mapping[str, RoleDef],
        caller: str,
    ) -> CallDef | None:
        callee_roles = [
            RoleDef(r.name.name, r.optional) for r in callee.roles if r.name.name in vocab.ROLES
        ]
        modes: tuple[str, ...] = ()
        if isinstance(callee, ast.AtomicSkill):
            f = callee.get("modes")
            modes = tuple(v.name for v in f.values if isinstance(v, ast.Ident)) if f else ()
        role_args: list[ast.Ident] = []
        mode: str | None = None
        ok = True
        for arg in call.args:
            role_word: ast.Ident | None
            if arg.second is not None:
                mode_word, role_word = arg.first, arg.second
            elif arg.first.name in caller_roles or arg.first.name in vocab.ROLES:
                mode_word, role_word = None, arg.first
            else:
                mode_word, role_word = arg.first, None
            if mode_word is not None:
                if mode_word.name not in modes:
                    known = list(modes)
                    if role_word is None:
                        close = difflib.get_close_matches(
                            mode_word.name, [*known, *caller_roles], n=1
                        )
                        hint = f" (did you mean {close[0]!r}?)" if close else ""
                        self.error(
                            mode_word.pos,
                            f"{mode_word.name!r}{hint} is neither a role of {caller!r} "
                            f"({', '.join(caller_roles) or 'none'}) nor a mode of "
                            f"{call.skill.name!r} ({', '.join(known) or 'none'})",
                        )
                    else:
                        self.error(
                            mode_word.pos,
                            unknown_name("mode", mode_word.name, known, f"of {call.skill.name!r}"),
                        )
                    ok = False
                elif mode is not None:
                    self.error(mode_word.pos, f"{call.skill.name!r} is given two modes")
                    ok = False
                else:
                    mode = mode_word.name
            if role_word is not None:
                if role_word.name not in caller_roles:
                    self.error(
                        role_word.pos,
                        f"{role_word.name!r} is not a role of {caller!r}; its roles: "
                        f"{', '.join(caller_roles) or 'none'}",
                    )
                    ok = False
                role_args.append(role_word)
        required = sum(1 for r in callee_roles if not r.optional)
        if not required <= len(role_args) <= len(callee_roles):
            spelled = ", ".join(r.name + ("?" if r.optional else "") for r in callee_roles)
            count = (
                str(required)
                if required == len(callee_roles)
                else f"{required} to {len(callee_roles)}"
            )
            self.error(
                call.skill.pos,
                f"{call.skill.name!r} takes {count} role argument"
                f"{'s' if len(callee_roles) != 1 else ''} ({spelled}), got {len(role_args)}",
            )
            return None
        if not ok:
            return None
        bindings: list[tuple[str, str]] = []
        for param, word in zip(callee_roles, role_args, strict=False):
            source = caller_roles[word.name]
            if source.optional and not param.optional:
                self.error(
                    word.pos,
                    f"optional role '{word.name}?' of {caller!r} is passed to required role "
                    f"{param.name!r} of {call.skill.name!r}",
                )
                ok = False
            bindings.append((param.name, word.name))
        if mode is None and modes:
            mode = modes[0]
        return CallDef(call.skill.name, tuple(bindings), mode) if ok else None

    def check_cycles(self, bodies: Mapping[str, tuple[CallDef, ...]]) -> set[str]:
        """Reports each cycle once, at the call that closes it; returns the skills on cycles."""
        on_cycle: set[str] = set()
        state: dict[str, int] = {}  # 1 visiting, 2 done
        metas = {n: s for n, s in self.skills.items() if isinstance(s, ast.MetaSkill)}

        def visit(name: str, path: list[str]) -> None:
            state[name] = 1
            for index, call in enumerate(bodies.get(name, ())):
                if call.skill not in metas:
                    continue
                if state.get(call.skill) == 1:
                    cycle = [*path[path.index(call.skill) :], call.skill]
                    on_cycle.update(cycle)
                    self.error(
                        metas[name].body[index].skill.pos,
                        f"cycle between rules: {' -> '.join(cycle)}",
                    )
                elif call.skill not in state:
                    visit(call.skill, [*path, call.skill])
            state[name] = 2

        for name in sorted(metas):
            if name not in state:
                visit(name, [name])
        return on_cycle

    def expand(
        self,
        name: str,
        bodies: Mapping[str, tuple[CallDef, ...]],
        atomic: Mapping[str, AtomicSkillDef],
    ) -> tuple[CallDef, ...]:
        out: list[CallDef] = []
        for call in bodies[name]:
            if call.skill in atomic:
                out.append(call)
                continue
            # A rule that names a meta skill: compose its bindings with ours.
            outer = dict(call.bindings)
            for inner in self.expand(call.skill, bodies, atomic):
                rebound = tuple(
                    (param, outer[arg]) for param, arg in inner.bindings if arg in outer
                )
                out.append(CallDef(inner.skill, rebound, inner.mode))
        return tuple(out)

    def check_verbs(self) -> None:
        owners: dict[str, str] = {}
        for file in self.files:
            for decl in file.declarations:
                if isinstance(decl, ast.AtomicSkill):
                    f = decl.get("verbs")
                    verbs = [str(v) for v in f.values] if f else []
                    pos = f.pos if f else decl.pos
                elif isinstance(decl, ast.MetaSkill):
                    verbs, pos = list(decl.verbs), decl.verbs_pos
                else:
                    continue
                for verb in verbs:
                    key = " ".join(verb.lower().split())
                    first = owners.get(key)
                    if first is not None and first != decl.name.name:
                        self.error(
                            pos,
                            f"verb {key!r} of {decl.name.name!r} is already a verb of {first!r}; "
                            "a verb must name one skill",
                        )
                    else:
                        owners.setdefault(key, decl.name.name)

    # ---- all together ---------------------------------------------------------------------------
    def _arms(self, meta: ast.MetaSkill) -> str:
        if meta.arms is None:
            return "single"
        if meta.arms.name not in vocab.ARM_USES:
            self.error(meta.arms.pos, unknown_name("arms value", meta.arms.name, vocab.ARM_USES))
            return "single"
        return meta.arms.name

    def positioned(
        self,
        name: str,
        bodies: Mapping[str, tuple[CallDef, ...]],
        atomic: Mapping[str, AtomicSkillDef],
    ) -> list[tuple[CallDef, SourcePos]]:
        """Rule `name`'s atomic calls, each at the position of its call in that rule (a
        call of another rule stands for all its steps)."""
        decl = self.skills[name]
        assert isinstance(decl, ast.MetaSkill)
        out: list[tuple[CallDef, SourcePos]] = []
        for call, written in zip(bodies[name], decl.body, strict=True):
            if call.skill in atomic:
                out.append((call, written.pos))
                continue
            outer = dict(call.bindings)
            for inner in self.expand(call.skill, bodies, atomic):
                rebound = tuple((p, outer[a]) for p, a in inner.bindings if a in outer)
                out.append((CallDef(inner.skill, rebound, inner.mode), written.pos))
        return out

    def run(self) -> SkillLibrary:
        self.collect()
        offsets, tolerances = self.check_classes()
        predicates = self.check_predicates()
        self.checked_predicates = predicates
        atomic: dict[str, AtomicSkillDef] = {}
        for name, decl in self.skills.items():
            if isinstance(decl, ast.AtomicSkill):
                checked = self.check_atomic(decl)
                if checked is not None:
                    atomic[name] = checked
        self.check_orphan_contracts()
        bodies: dict[str, tuple[CallDef, ...]] = {}
        roles: dict[str, tuple[RoleDef, ...]] = {}
        verbs: dict[str, tuple[str, ...]] = {}
        for name, decl in self.skills.items():
            if isinstance(decl, ast.MetaSkill):
                checked_meta = self.check_meta(decl)
                if checked_meta is not None:
                    roles[name], bodies[name] = checked_meta
                    verbs[name] = self._verbs(
                        ast.SkillField("verbs", decl.verbs, pos=decl.verbs_pos)
                    )
        on_cycle = self.check_cycles(bodies)
        self.check_verbs()
        arms = {name: self._arms(decl) for name, decl in self.skills.items()
                if isinstance(decl, ast.MetaSkill)}
        complete = all(s in atomic or s in bodies for b in bodies.values()
                       for s in (c.skill for c in b))
        if not self.diagnostics and complete:
            for name in sorted(bodies):
                if name in on_cycle:
                    continue
                steps = self.positioned(name, bodies, atomic)
                for pos, message in (
                    *check_decomposition(name, arms[name], steps, atomic, predicates),
                    *check_needs(name, [c for c, _ in steps], atomic),
                ):
                    self.error(pos, message)
        if self.diagnostics:
            raise DslDiagnostics(self.diagnostics)
        meta = {
            name: MetaSkillDef(
                name, roles[name], verbs[name], bodies[name], self.expand(name, bodies, atomic),
                arms[name],
            )
            for name in sorted(bodies)
            if name not in on_cycle
        }
        return SkillLibrary(
            predicates=dict(sorted(predicates.items())),
            offset_classes=offsets,
            tolerance_classes=tolerances,
            atomic=dict(sorted(atomic.items())),
            meta=meta,
            sources=tuple(f.path for f in self.files),
        )


def check_sources(
    files: Sequence[ast.SourceFile], source_lines: Mapping[str, list[str]] | None = None
) -> SkillLibrary:
    """Checks parsed sources together and builds the library.

    Raises:
        DslDiagnostics: every semantic problem, each at its position.
    """
    try:
        return _Checker(files).run()
    except DslDiagnostics as exc:
        raise DslDiagnostics(exc.diagnostics, source_lines) from None
