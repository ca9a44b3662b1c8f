"""Checks of an atomic skill's stages: fields, primitive, offset, tolerance, gripper and
what the stage touches.

A stage's mode is one of its skill's; its offset is what its primitive moves by (`class
of role.dimension`, or no field when it moves by none), its class one of the offset
table's; its tolerance class one of the tolerance table's (or `?`); it touches one of the
skill's roles or `nothing`; the point it places is one of the hand's contact points.
"""

from dataclasses import dataclass

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.declaration_index import DeclarationIndex
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.field_check import index_fields
from maniskill.dsl.name_lookup import look_up
from maniskill.dsl.primitive_call_check import check_primitive_call
from maniskill.dsl.primitive_catalog import PRIMITIVES, OffsetUse
from maniskill.dsl.skill_scope import SkillScope
from maniskill.dsl.source_pos import SourcePos
from maniskill.library import (
    BLANK,
    Blank,
    PrimitiveArgValue,
    ScaleRef,
    StageDef,
    unknown_name,
)

#: A checked offset: no problem, the class (BLANK: `?`; None: no offset) and its scale.
CheckedOffset = tuple[bool, str | Blank | None, ScaleRef | None]


@dataclass(frozen=True)
class StageChecker:
    """Checks stages against the class tables of `index`, reporting to `sink`."""

    index: DeclarationIndex
    sink: DiagnosticSink

    def check(self, stage: ast.Stage, scope: SkillScope) -> StageDef | None:
        """The stage of skill `scope`, or None if it has a problem."""
        label = f"stage {stage.name.name!r} of {scope.skill!r}"
        ok = self._mode(stage, scope)
        fields_ok, fields = index_fields(stage.fields, vocab.REQUIRED_STAGE_FIELDS, label,
                                         label, stage.name.pos, self.sink)
        ok = ok and fields_ok
        primitive_name: str | None = None
        args: tuple[tuple[str, PrimitiveArgValue], ...] = ()
        primitive_field = fields.get("primitive")
        if primitive_field is not None:
            assert isinstance(primitive_field.value, ast.PrimitiveCall)
            checked = check_primitive_call(primitive_field.value, scope, self.sink)
            if checked is None:
                ok = False
            else:
                primitive_name, args = checked
        offset_ok, offset_class, scale = self._offset(fields.get("offset"), primitive_name,
                                                      scope.roles, stage.name.pos)
        ok = ok and offset_ok
        tolerance = self._tolerance(fields.get("tolerance"))
        gripper_ok, gripper = self._gripper(fields.get("gripper"))
        touches_ok, touches = self._touches(fields.get("touches"), scope, label)
        point_ok, point = self._point(fields.get("point"))
        ok = ok and gripper_ok and touches_ok and point_ok
        if not ok or primitive_name is None or tolerance is None:
            return None
        return StageDef(stage.name.name, stage.mode.name if stage.mode else None,
                        primitive_name, args, offset_class, scale, tolerance, gripper,
                        pos=stage.pos, touches=touches, point=point)

    def _mode(self, stage: ast.Stage, scope: SkillScope) -> bool:
        if stage.mode is not None and stage.mode.name not in scope.modes:
            self.sink.error(stage.mode.pos, unknown_name("mode", stage.mode.name, scope.modes,
                                                         f"of {scope.skill!r}"))
            return False
        return True

    def _offset(self, f: ast.StageField | None, primitive: str | None,
                roles: tuple[str, ...], stage_pos: SourcePos) -> CheckedOffset:
        use = PRIMITIVES[primitive].offset if primitive else None
        if f is not None and isinstance(f.value, ast.OffsetNone):
            # One way to say it: no offset is no field (`msf fmt` drops `offset: none`).
            self.sink.error(f.pos, "'offset: none' says what leaving the field out says; "
                            "leave it out (msf fmt does)")
            return False, None, None
        if f is None:
            if use is OffsetUse.REQUIRED:
                self.sink.error(stage_pos, f"primitive {primitive!r} moves by the stage's "
                                "offset; give 'offset: <class> of <role>.<dimension>'")
                return False, None, None
            return True, None, None
        assert isinstance(f.value, ast.ScaledOffset)
        return self._scaled_offset(f.value, primitive, use, roles)

    def _scaled_offset(self, value: ast.ScaledOffset, primitive: str | None,
                       use: OffsetUse | None, roles: tuple[str, ...]) -> CheckedOffset:
        """`class of role.dimension` (or `? of role.dimension`)."""
        ok = True
        if use is OffsetUse.NONE:
            self.sink.error(value.pos, f"primitive {primitive!r} moves by no offset; leave "
                            "the offset field out")
            ok = False
        cls: str | Blank
        if isinstance(value.offset_class, ast.Hole):
            cls = BLANK
        else:
            cls = value.offset_class.name
            if look_up(self.index.offsets, value.offset_class, "offset class", self.sink) is None:
                ok = False
        if value.role.name not in roles:
            self.sink.error(value.role.pos, f"{value.role.name!r} is not a role of this "
                            f"skill; its roles: {', '.join(roles) if roles else 'none'}")
            ok = False
        if value.dimension.name not in vocab.DIMENSIONS:
            self.sink.error(value.dimension.pos, unknown_name(
                "dimension", value.dimension.name, vocab.DIMENSIONS))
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
        if look_up(self.index.tolerances, f.value, "tolerance class", self.sink) is None:
            return None
        return f.value.name

    def _gripper(self, f: ast.StageField | None) -> tuple[bool, str]:
        """(no problem, the gripper action; `keep` when none is given)."""
        if f is None:
            return True, "keep"
        value = f.value
        assert isinstance(value, ast.Ident)
        if value.name not in vocab.GRIPPER_ACTIONS:
            self.sink.error(value.pos, unknown_name("gripper action", value.name,
                                                    vocab.GRIPPER_ACTIONS))
            return False, value.name
        return True, value.name

    def _point(self, f: ast.StageField | None) -> tuple[bool, str]:
        """(no problem, the point of the hand the stage places; the tool centre when none
        is given)."""
        if f is None:
            return True, vocab.CONTACT_POINTS[0]
        value = f.value
        assert isinstance(value, ast.Ident)
        if value.name not in vocab.CONTACT_POINTS:
            self.sink.error(value.pos, unknown_name("point", value.name, vocab.CONTACT_POINTS))
            return False, value.name
        return True, value.name

    def _touches(self, f: ast.StageField | None, scope: SkillScope, label: str
                 ) -> tuple[bool, str | None]:
        """(no problem, the role or `nothing` the stage touches; None when not said)."""
        if f is None:
            return True, None
        value = f.value
        assert isinstance(value, ast.Ident)
        if value.name not in (*scope.roles, vocab.NOTHING):
            self.sink.error(value.pos, f"{label} touches {value.name!r}, which is not a role "
                            f"of {scope.skill!r} ({', '.join(scope.roles) or 'none'}) nor "
                            "'nothing'")
            return False, value.name
        return True, value.name
