"""Checks of a stage's primitive call against `primitive_catalog`.

The primitive must exist and get each of its parameters once; a quantity parameter takes
a length or angle within the catalog's bounds (or `?`); a symbolic one takes one of its
forms, with as many keypoint labels as the form has, each a keypoint of the skill's
contract (and a target-relative form only in a skill with a `target` role).
"""

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.name_lookup import look_up
from maniskill.dsl.primitive_catalog import PRIMITIVES, QUANTITY_BOUNDS, SYMBOLS, ParamKind
from maniskill.dsl.skill_scope import SkillScope
from maniskill.dsl.unit_check import check_angle, check_length
from maniskill.library import BLANK, PrimitiveArgValue, QuantityArg, SymbolArg, unknown_name

#: A checked primitive call: its name and its arguments in the catalog's order.
CheckedPrimitive = tuple[str, tuple[tuple[str, PrimitiveArgValue], ...]]


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def check_primitive_call(call: ast.PrimitiveCall, scope: SkillScope, sink: DiagnosticSink
                         ) -> CheckedPrimitive | None:
    """The primitive and its argument values, or None if the call has a problem."""
    primitive = look_up(PRIMITIVES, call.name, "stage primitive", sink)
    if primitive is None:
        return None
    ok = True
    given: dict[str, ast.PrimitiveArg] = {}
    for arg in call.args:
        if primitive.param(arg.name.name) is None:
            sink.error(arg.name.pos, unknown_name("parameter", arg.name.name,
                                                  [p for p, _ in primitive.params],
                                                  f"of {primitive.name!r}"))
            ok = False
        elif arg.name.name in given:
            sink.error(arg.name.pos, f"parameter {arg.name.name!r} given twice")
            ok = False
        else:
            given[arg.name.name] = arg
    values: list[tuple[str, PrimitiveArgValue]] = []
    for param, kind in primitive.params:
        if param not in given:
            sink.error(call.name.pos, f"primitive {primitive.name!r} needs parameter "
                       f"{param!r} ({kind.value})")
            ok = False
            continue
        value = _arg_value(given[param], kind, scope, sink)
        if value is None:
            ok = False
        else:
            values.append((param, value))
    return (primitive.name, tuple(values)) if ok else None


def _arg_value(arg: ast.PrimitiveArg, kind: ParamKind, scope: SkillScope,
               sink: DiagnosticSink) -> PrimitiveArgValue | None:
    if isinstance(arg.value, ast.Hole):
        return BLANK
    if kind in QUANTITY_BOUNDS:
        return _quantity(arg, kind, sink)
    return _symbol(arg, kind, scope, sink)


def _quantity(arg: ast.PrimitiveArg, kind: ParamKind, sink: DiagnosticSink
              ) -> QuantityArg | None:
    value = arg.value
    low, high, unit = QUANTITY_BOUNDS[kind]
    if not isinstance(value, ast.Quantity):
        sink.error(value.pos, f"parameter {arg.name.name!r} takes a {kind.value} in {unit} "
                   f"(e.g. {high / 2:g} {unit}) or ?")
        return None
    check_unit = check_length if kind is ParamKind.LENGTH else check_angle
    if not check_unit(value, arg.name.name, sink):
        return None
    if not low <= value.si <= high:
        sink.error(value.pos, f"{arg.name.name} {value.si:g} {unit} is outside "
                   f"{low:g} .. {high:g} {unit}")
        return None
    return QuantityArg(value.si, unit)


def _symbol(arg: ast.PrimitiveArg, kind: ParamKind, scope: SkillScope, sink: DiagnosticSink
            ) -> SymbolArg | None:
    value = arg.value
    forms = {f.name: f for f in SYMBOLS[kind]}
    if not isinstance(value, ast.Symbol):
        sink.error(value.pos, f"parameter {arg.name.name!r} takes {_article(kind.value)} "
                   f"{kind.value}: one of "
                   f"{', '.join(f.spelled(('…',) * f.keypoints) for f in SYMBOLS[kind])}")
        return None
    form = forms.get(value.name.name)
    if form is None:
        sink.error(value.name.pos, unknown_name(kind.value, value.name.name, list(forms)))
        return None
    if len(value.args) != form.keypoints:
        sink.error(value.name.pos, f"{form.name!r} takes {form.keypoints} keypoint label"
                   f"{'s' if form.keypoints != 1 else ''}, got {len(value.args)}")
        return None
    if form.needs_target and "target" not in scope.roles:
        sink.error(value.name.pos, f"{form.name!r} needs a target, but {scope.skill!r} has "
                   "no 'target' role")
        return None
    if not _labels_in_contract(value.args, scope, sink):
        return None
    return SymbolArg(form.name, tuple(a.name for a in value.args))


def _labels_in_contract(labels: tuple[ast.Ident, ...], scope: SkillScope,
                        sink: DiagnosticSink) -> bool:
    """Whether every keypoint label is one of the contract's (true without a contract)."""
    if scope.contract is None:
        return True
    known = [k.label.name for k in scope.contract.keypoints]
    ok = True
    for label in labels:
        if label.name not in known:
            sink.error(label.pos, f"keypoint {label.name!r} is not in the contract of "
                       f"{scope.skill!r} ({scope.contract.pos}); its keypoints: "
                       f"{', '.join(known) if known else 'none'}")
            ok = False
    return ok
