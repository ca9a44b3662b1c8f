"""`msf fmt`: the canonical layout of a source, comments kept.

Layout rules: two-space indentation; one declaration or field per line; a
blank line before every multi-line declaration and every stage; other blank
lines are kept where the source had them (at most one in a row); comments stay
where they were, before the line they preceded or at the end of their line.
Formatting is idempotent, and `parse(format(x)) == parse(x)`.
"""

from dataclasses import dataclass, field

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab

INDENT = "  "


def number(value: float) -> str:
    """The shortest text that reads back as `value` (`2`, `0.15`, `1e-05`)."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def quote(text: str) -> str:
    """`text` as a DSL string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _quantity(q: ast.Quantity) -> str:
    return f"{number(q.value)} {q.unit}"


def _range(r: ast.QuantityRange) -> str:
    return f"{number(r.low)} .. {number(r.high)} {r.unit}"


def _roles(roles: tuple[ast.Role, ...]) -> str:
    return ", ".join(r.name.name + ("?" if r.optional else "") for r in roles)


def _condition(c: ast.Condition) -> str:
    text = c.predicate.name
    if c.args:
        text += f"({', '.join(a.name for a in c.args)})"
    text = f"not {text}" if c.negated else text
    return f"{text} when {c.mode.name}" if c.mode else text


def _meaning(m: ast.PredicateMeaning | None) -> str:
    if m is None:
        return ""
    return f" = {m.name.name}" + (f"({m.arg.name})" if m.arg else "")


def _arg_value(v: ast.ArgValue) -> str:
    if isinstance(v, ast.Hole):
        return "?"
    if isinstance(v, ast.Quantity):
        return _quantity(v)
    if v.args:
        return f"{v.name.name}({', '.join(a.name for a in v.args)})"
    return v.name.name


def _skill_field(f: ast.SkillField) -> str:
    if f.key == "verbs":
        return "verbs: " + ", ".join(quote(str(v)) for v in f.values)
    if f.key in ("pre", "post"):
        return f"{f.key}: " + ", ".join(
            _condition(c) for c in f.values if isinstance(c, ast.Condition)
        )
    if f.key == "modes":
        return "modes: " + " | ".join(v.name for v in f.values if isinstance(v, ast.Ident))
    value = f.values[0]
    return f"{f.key}: {value.name if isinstance(value, ast.Ident) else value}"


def _stage_field(f: ast.StageField) -> str:
    value = f.value
    if isinstance(value, ast.PrimitiveCall):
        args = ", ".join(f"{a.name.name}: {_arg_value(a.value)}" for a in value.args)
        return f"primitive: {value.name.name}({args})"
    if isinstance(value, ast.ScaledOffset):
        cls = "?" if isinstance(value.offset_class, ast.Hole) else value.offset_class.name
        return f"offset: {cls} of {value.role.name}.{value.dimension.name}"
    if isinstance(value, ast.Hole):
        return f"{f.key}: ?"
    assert isinstance(value, ast.Ident), value  # `offset: none` is never written
    return f"{f.key}: {value.name}"


def _need_item(item: ast.NeedItem) -> str:
    if item.key == "normal":
        if isinstance(item.value, ast.RangeNormal):
            return f"normal: {_range(item.value.angles)} from {item.value.reference.name}"
        assert isinstance(item.value, ast.Ident)
        return f"normal: {item.value.name}"
    assert isinstance(item.value, str)
    if item.key == "part":
        return f"part: {quote(item.value)}"
    assert item.name is not None
    return f"keypoint {item.name.name}: {quote(item.value)}"


def _call_arg(a: ast.CallArg) -> str:
    # A mode carries its `@`; one written without it (the older syntax) gets it here: a
    # first word that is not a role, or one followed by a role, is a mode.
    mode = a.marked or a.second is not None or a.first.name not in vocab.ROLES
    return ("@" if mode else "") + a.first.name + (f" {a.second.name}" if a.second else "")


def _call(c: ast.Call) -> str:
    return f"{c.skill.name}({', '.join(_call_arg(a) for a in c.args)})"


def _normal(n: ast.NormalConstraint) -> str:
    spec = n.spec
    if isinstance(spec, ast.Hole):
        text = "?"
    elif isinstance(spec, ast.NamedNormal):
        text = spec.name.name
    else:
        text = f"{_range(spec.angles)} from {spec.reference.name}"
    if n.tolerance is not None:
        text += f" tolerance {_quantity(n.tolerance)}"
    return f"normal: {text}"


@dataclass
class _Writer:
    comments: list[ast.Comment]
    out: list[str] = field(default_factory=list)
    last_line: int = 0  # the source line of what was written last

    def _blank(self) -> None:
        if self.out and self.out[-1] != "" and not self.out[-1].endswith("{"):
            self.out.append("")

    def _gap(self, line: int) -> None:
        if self.last_line and line - self.last_line >= 2:
            self._blank()

    def _leading(self, line: int, depth: int) -> None:
        while self.comments and self.comments[0].pos.line < line:
            comment = self.comments.pop(0)
            self._gap(comment.pos.line)
            self.out.append(INDENT * depth + comment.text.rstrip())
            self.last_line = comment.pos.line

    def line(
        self, text: str, depth: int, start: int, end: int | None = None, *, spaced: bool = False
    ) -> None:
        """Writes one output line for source lines start..end, with its comments.

        A comment on the first line stays at its end; comments inside a
        multi-line span move above the line, where a second run leaves them.
        """
        end = start if end is None else end
        if spaced:
            self._blank()
        self._leading(start, depth)
        self._gap(start)
        trailing = ""
        while self.comments and self.comments[0].pos.line <= end:
            comment = self.comments.pop(0)
            if comment.pos.line == start and not trailing:
                trailing = "  " + comment.text.rstrip()
            else:
                self.out.append(INDENT * depth + comment.text.rstrip())
        self.out.append(INDENT * depth + text + trailing)
        self.last_line = end

    def close(self, depth: int, line: int) -> None:
        """Writes a closing brace, after the comments that stand before it."""
        self._leading(line, depth + 1)
        self.line("}", depth, line)

    def finish(self) -> str:
        self._leading(10**9, 0)
        while self.out and self.out[-1] == "":
            self.out.pop()
        return "\n".join(self.out) + "\n" if self.out else ""


def format_file(source: ast.SourceFile) -> str:
    """The canonical text of a parsed file (see the module docstring)."""
    w = _Writer(sorted(source.comments, key=lambda c: (c.pos.line, c.pos.col)))
    for decl in source.declarations:
        start, end = decl.pos.line, decl.pos.end_line
        match decl:
            case ast.PredicateDecl():
                params = ", ".join(p.name for p in decl.params)
                w.line(
                    f"predicate {decl.name.name}({params}) {quote(decl.meaning)}"
                    f"{_meaning(decl.symbolic)}",
                    0,
                    start,
                    end,
                )
            case ast.OffsetClass():
                w.line(
                    f"offset class {decl.name.name} = {number(decl.fraction_low)} .. "
                    f"{number(decl.fraction_high)} x, floor {_quantity(decl.floor)}, "
                    f"ceiling {_quantity(decl.ceiling)}",
                    0,
                    start,
                    end,
                )
            case ast.ToleranceClass():
                w.line(
                    f"tolerance class {decl.name.name} = position {_range(decl.position)}, "
                    f"orientation {_range(decl.orientation)}",
                    0,
                    start,
                    end,
                )
            case ast.AtomicSkill():
                w.line(
                    f"atomic skill {decl.name.name}({_roles(decl.roles)}) {{", 0, start, spaced=True
                )
                for f in decl.fields:
                    w.line(_skill_field(f), 1, f.pos.line, f.pos.end_line)
                members: list[ast.Stage | ast.Need] = sorted(
                    [*decl.stages, *decl.needs], key=lambda m: (m.pos.line, m.pos.col)
                )
                for member in members:
                    when = f" when {member.mode.name}" if member.mode else ""
                    if isinstance(member, ast.Need):
                        w.line(f"need {member.name.name}{when} on {member.role.name} "
                               f"{quote(member.why)} {{", 1, member.pos.line, spaced=True)
                        for asked in member.items:
                            w.line(_need_item(asked), 2, asked.pos.line, asked.pos.end_line)
                        w.close(1, member.end_pos.line)
                        continue
                    w.line(f"stage {member.name.name}{when} {{", 1, member.pos.line, spaced=True)
                    for sf in member.fields:
                        if isinstance(sf.value, ast.OffsetNone):
                            # The same as no offset field, the canonical form; a comment
                            # on its line moves to the next one.
                            w.last_line = sf.pos.end_line
                            continue
                        w.line(_stage_field(sf), 2, sf.pos.line, sf.pos.end_line)
                    w.close(1, member.end_pos.line)
                w.close(0, decl.end_pos.line)
            case ast.MetaSkill():
                body = " -> ".join(_call(c) for c in decl.body)
                header = f"meta skill {decl.name.name}({_roles(decl.roles)}) = {body}"
                fields = [(f.pos.line, f.pos.end_line, _skill_field(f)) for f in decl.fields]
                if fields:
                    header_end = max(start, fields[0][0] - 1)
                    w.line(header, 0, start, header_end, spaced=True)
                    for index, (line, last, text) in enumerate(fields):
                        w.line(text, 1, line, end if index == len(fields) - 1 else last)
                else:
                    w.line(header, 0, start, end, spaced=True)
            case ast.Contract():
                w.line(f"contract {decl.skill.name} {{", 0, start, spaced=True)
                items: list[ast.Keypoint | ast.NormalConstraint] = sorted(
                    [*decl.keypoints, *decl.normals], key=lambda i: (i.pos.line, i.pos.col)
                )
                for item in items:
                    if isinstance(item, ast.Keypoint):
                        desc = (
                            "?"
                            if isinstance(item.description, ast.Hole)
                            else quote(item.description)
                        )
                        text = f"keypoint {item.label.name} on {item.role.name}: {desc}"
                    else:
                        text = _normal(item)
                    w.line(text, 1, item.pos.line, item.pos.end_line)
                w.close(0, decl.end_pos.line)
    return w.finish()
