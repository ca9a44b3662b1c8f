"""Turns Lark's parse tree into the frozen syntax tree of `maniskill.dsl.ast`.

Purely structural: it neither resolves names nor rejects anything the grammar
accepted; the checker does that, with positions, on the result.
"""

import re
from typing import Any

from lark import Token, Transformer, v_args
from lark.tree import Meta

from maniskill.dsl import ast
from maniskill.dsl.source_pos import SourcePos

_ESCAPE = re.compile(r'\\(["\\])')


def unquote(literal: str) -> str:
    """The text of a STRING token: quotes removed, `\\"` and `\\\\` unescaped."""
    return _ESCAPE.sub(r"\1", literal[1:-1])


@v_args(meta=True)
class TreeBuilder(Transformer[Token, list[ast.Declaration]]):
    """A Lark transformer building `ast` nodes for the file at `path`."""

    def __init__(self, path: str) -> None:
        super().__init__()
        self.path = path

    # -- positions ---------------------------------------------------------------
    def _span(self, meta: Meta) -> SourcePos:
        if meta.empty:
            return SourcePos(self.path, 1, 1, 1, 1)
        return SourcePos(self.path, meta.line, meta.column, meta.end_line, meta.end_column)

    def _end(self, meta: Meta) -> SourcePos:
        """The position of the last character of a node (its closing brace)."""
        return SourcePos(
            self.path, meta.end_line, meta.end_column - 1, meta.end_line, meta.end_column
        )

    def _ident(self, token: Token) -> ast.Ident:
        pos = SourcePos(
            self.path,
            token.line or 1,
            token.column or 1,
            token.end_line or 1,
            token.end_column or 1,
        )
        return ast.Ident(str(token), pos=pos)

    # -- file ------------------------------------------------------------------------
    def start(self, meta: Meta, children: list[Any]) -> list[ast.Declaration]:
        return list(children)

    def names(self, meta: Meta, children: list[Token]) -> tuple[ast.Ident, ...]:
        return tuple(self._ident(t) for t in children)

    def predicate_decl(self, meta: Meta, children: list[Any]) -> ast.PredicateDecl:
        name, params, meaning, symbolic = children
        return ast.PredicateDecl(
            self._ident(name), params or (), unquote(str(meaning)), symbolic,
            pos=self._span(meta),
        )

    def predicate_meaning(self, meta: Meta, children: list[Any]) -> ast.PredicateMeaning:
        name, arg = children
        return ast.PredicateMeaning(
            self._ident(name), self._ident(arg) if arg is not None else None,
            pos=self._span(meta),
        )

    def offset_class(self, meta: Meta, children: list[Any]) -> ast.OffsetClass:
        name, low, high, floor, ceiling = children
        return ast.OffsetClass(
            self._ident(name), float(low), float(high), floor, ceiling, pos=self._span(meta)
        )

    def tolerance_class(self, meta: Meta, children: list[Any]) -> ast.ToleranceClass:
        name, position, orientation = children
        return ast.ToleranceClass(self._ident(name), position, orientation, pos=self._span(meta))

    # -- atomic skills --------------------------------------------------------------
    def atomic_skill(self, meta: Meta, children: list[Any]) -> ast.AtomicSkill:
        name, roles, *rest = children
        fields = tuple(c for c in rest if isinstance(c, ast.SkillField))
        stages = tuple(c for c in rest if isinstance(c, ast.Stage))
        needs = tuple(c for c in rest if isinstance(c, ast.Need))
        return ast.AtomicSkill(
            self._ident(name),
            roles or (),
            fields,
            stages,
            pos=self._span(meta),
            end_pos=self._end(meta),
            needs=needs,
        )

    def need(self, meta: Meta, children: list[Any]) -> ast.Need:
        name, mode, role, why, *items = children
        return ast.Need(self._ident(name), mode, self._ident(role), unquote(str(why)),
                        tuple(items), pos=self._span(meta), end_pos=self._end(meta))

    def need_normal(self, meta: Meta, children: list[Any]) -> ast.NeedItem:
        value = children[0]
        named = isinstance(value, Token)
        return ast.NeedItem("normal", None, self._ident(value) if named else value,
                            pos=self._span(meta))

    def need_keypoint(self, meta: Meta, children: list[Token]) -> ast.NeedItem:
        label, text = children
        return ast.NeedItem("keypoint", self._ident(label), unquote(str(text)),
                            pos=self._span(meta))

    def need_part(self, meta: Meta, children: list[Token]) -> ast.NeedItem:
        return ast.NeedItem("part", None, unquote(str(children[0])), pos=self._span(meta))

    def roles(self, meta: Meta, children: list[ast.Role]) -> tuple[ast.Role, ...]:
        return tuple(children)

    def role(self, meta: Meta, children: list[Any]) -> ast.Role:
        name, optional = children
        return ast.Role(self._ident(name), optional is not None, pos=self._span(meta))

    def _skill_field(self, key: str, meta: Meta, values: list[Any]) -> ast.SkillField:
        converted = tuple(self._ident(v) if isinstance(v, Token) else v for v in values)
        return ast.SkillField(key, converted, pos=self._span(meta))

    def contact_field(self, meta: Meta, children: list[Any]) -> ast.SkillField:
        return self._skill_field("contact", meta, children)

    def arms_field(self, meta: Meta, children: list[Any]) -> ast.SkillField:
        return self._skill_field("arms", meta, children)

    def modes_field(self, meta: Meta, children: list[Any]) -> ast.SkillField:
        return self._skill_field("modes", meta, children)

    def verbs_field(self, meta: Meta, children: list[Token]) -> ast.SkillField:
        return ast.SkillField(
            "verbs", tuple(unquote(str(t)) for t in children), pos=self._span(meta)
        )

    def pre_field(self, meta: Meta, children: list[Any]) -> ast.SkillField:
        return self._skill_field("pre", meta, children)

    def post_field(self, meta: Meta, children: list[Any]) -> ast.SkillField:
        return self._skill_field("post", meta, children)

    def condition(self, meta: Meta, children: list[Any]) -> ast.Condition:
        negation, name, args, mode = children
        return ast.Condition(
            self._ident(name), args or (), negation is not None, mode, pos=self._span(meta)
        )

    def stage(self, meta: Meta, children: list[Any]) -> ast.Stage:
        name, mode, *fields = children
        return ast.Stage(
            self._ident(name), mode, tuple(fields), pos=self._span(meta), end_pos=self._end(meta)
        )

    def when(self, meta: Meta, children: list[Token]) -> ast.Ident:
        return self._ident(children[0])

    def primitive_field(self, meta: Meta, children: list[Any]) -> ast.StageField:
        name, args = children
        call = ast.PrimitiveCall(self._ident(name), args or (), pos=self._span(meta))
        return ast.StageField("primitive", call, pos=self._span(meta))

    def primitive_args(
        self, meta: Meta, children: list[ast.PrimitiveArg]
    ) -> tuple[ast.PrimitiveArg, ...]:
        return tuple(children)

    def primitive_arg(self, meta: Meta, children: list[Any]) -> ast.PrimitiveArg:
        name, value = children
        return ast.PrimitiveArg(self._ident(name), value, pos=self._span(meta))

    def symbol(self, meta: Meta, children: list[Any]) -> ast.Symbol:
        name, args = children
        return ast.Symbol(self._ident(name), args or (), pos=self._span(meta))

    def offset_field(self, meta: Meta, children: list[Any]) -> ast.StageField:
        return ast.StageField("offset", children[0], pos=self._span(meta))

    def offset_none(self, meta: Meta, children: list[Any]) -> ast.OffsetNone:
        return ast.OffsetNone(pos=self._span(meta))

    def offset_scaled(self, meta: Meta, children: list[Any]) -> ast.ScaledOffset:
        offset_class, role, dimension = children
        return ast.ScaledOffset(
            offset_class, self._ident(role), self._ident(dimension), pos=self._span(meta)
        )

    def tolerance_field(self, meta: Meta, children: list[Any]) -> ast.StageField:
        return ast.StageField("tolerance", children[0], pos=self._span(meta))

    def class_name(self, meta: Meta, children: list[Token]) -> ast.Ident:
        return self._ident(children[0])

    def gripper_field(self, meta: Meta, children: list[Token]) -> ast.StageField:
        return ast.StageField("gripper", self._ident(children[0]), pos=self._span(meta))

    def touches_field(self, meta: Meta, children: list[Token]) -> ast.StageField:
        return ast.StageField("touches", self._ident(children[0]), pos=self._span(meta))

    def point_field(self, meta: Meta, children: list[Token]) -> ast.StageField:
        return ast.StageField("point", self._ident(children[0]), pos=self._span(meta))

    # -- meta skills -------------------------------------------------------------------
    def meta_skill(self, meta: Meta, children: list[Any]) -> ast.MetaSkill:
        name, roles, *rest = children
        calls = [c for c in rest if isinstance(c, ast.Call)]
        fields = [c for c in rest if isinstance(c, ast.SkillField)]
        verbs: tuple[str, ...] = ()
        verbs_pos = self._span(meta)
        arms: ast.Ident | None = None
        # A repeated field: the first counts (the checker reports the others).
        for field in reversed(fields):
            if field.key == "verbs":
                verbs, verbs_pos = tuple(str(v) for v in field.values), field.pos
            elif field.key == "arms":
                value = field.values[0]
                assert isinstance(value, ast.Ident)
                arms = value
        return ast.MetaSkill(
            self._ident(name),
            roles or (),
            tuple(calls),
            verbs,
            pos=self._span(meta),
            verbs_pos=verbs_pos,
            arms=arms,
            fields=tuple(fields),
        )

    def call(self, meta: Meta, children: list[Any]) -> ast.Call:
        name, args = children
        return ast.Call(self._ident(name), args or (), pos=self._span(meta))

    def call_args(self, meta: Meta, children: list[ast.CallArg]) -> tuple[ast.CallArg, ...]:
        return tuple(children)

    def call_arg(self, meta: Meta, children: list[Any]) -> ast.CallArg:
        mark, first, second = children
        return ast.CallArg(
            self._ident(first),
            self._ident(second) if second is not None else None,
            pos=self._span(meta),
            marked=mark is not None,
        )

    # -- contracts -----------------------------------------------------------------------
    def contract(self, meta: Meta, children: list[Any]) -> ast.Contract:
        name, *items = children
        return ast.Contract(
            self._ident(name),
            tuple(i for i in items if isinstance(i, ast.Keypoint)),
            tuple(i for i in items if isinstance(i, ast.NormalConstraint)),
            pos=self._span(meta),
            end_pos=self._end(meta),
        )

    def keypoint(self, meta: Meta, children: list[Any]) -> ast.Keypoint:
        label, role, description = children
        text = description if isinstance(description, ast.Hole) else unquote(str(description))
        return ast.Keypoint(self._ident(label), self._ident(role), text, pos=self._span(meta))

    def normal_field(self, meta: Meta, children: list[Any]) -> ast.NormalConstraint:
        spec, tolerance = children
        return ast.NormalConstraint(spec, tolerance, pos=self._span(meta))

    def normal_named(self, meta: Meta, children: list[Token]) -> ast.NamedNormal:
        return ast.NamedNormal(self._ident(children[0]), pos=self._span(meta))

    def normal_range(self, meta: Meta, children: list[Any]) -> ast.RangeNormal:
        angles, reference = children
        return ast.RangeNormal(angles, self._ident(reference), pos=self._span(meta))

    def normal_tolerance(self, meta: Meta, children: list[Any]) -> ast.Quantity:
        quantity: ast.Quantity = children[0]
        return quantity

    # -- values ------------------------------------------------------------------------------
    def quantity(self, meta: Meta, children: list[Token]) -> ast.Quantity:
        number, unit = children
        return ast.Quantity(float(number), str(unit), pos=self._span(meta))

    def quantity_range(self, meta: Meta, children: list[Token]) -> ast.QuantityRange:
        low, high, unit = children
        return ast.QuantityRange(float(low), float(high), str(unit), pos=self._span(meta))

    def hole(self, meta: Meta, children: list[Token]) -> ast.Hole:
        return ast.Hole(pos=self._span(meta))
