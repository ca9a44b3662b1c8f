"""Checks of predicate declarations: parameters named once, and a meaning over the state.

A predicate means `holds(PARAM)`, `holds(nothing)`, `pins(PARAM)` or `sensed`; one
without a meaning, or whose meaning names no parameter of its own, is left out.
"""

from collections.abc import Mapping

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.library import Predicate, unknown_name


def check_predicates(decls: Mapping[str, ast.PredicateDecl], sink: DiagnosticSink
                     ) -> dict[str, Predicate]:
    """The predicates with a valid meaning, by name; every problem goes to `sink`."""
    out: dict[str, Predicate] = {}
    for name, decl in decls.items():
        seen: set[str] = set()
        for param in decl.params:
            if param.name in seen:
                sink.error(param.pos, f"duplicate parameter {param.name!r} of predicate "
                           f"{name!r}")
            seen.add(param.name)
        params = tuple(p.name for p in decl.params)
        symbolic = _meaning(decl, params, sink)
        if symbolic is not None:
            out[name] = Predicate(name, params, decl.meaning, *symbolic)
    return out


def _meaning(decl: ast.PredicateDecl, params: tuple[str, ...], sink: DiagnosticSink
             ) -> tuple[str, str | None] | None:
    """(meaning, subject) of `= holds(x)`, `= pins(x)`, `= sensed`; None if wrong."""
    name = decl.name.name
    if decl.symbolic is None:
        sink.error(decl.name.pos, f"predicate {name!r} has no meaning over the execution "
                   "state; end it with '= holds(PARAM)', '= holds(nothing)', "
                   "'= pins(PARAM)' or '= sensed'")
        return None
    word, arg = decl.symbolic.name, decl.symbolic.arg
    if word.name not in vocab.PREDICATE_MEANINGS:
        sink.error(word.pos, unknown_name("predicate meaning", word.name,
                                          vocab.PREDICATE_MEANINGS))
        return None
    if word.name == "sensed":
        if arg is not None:
            sink.error(arg.pos, "'sensed' takes no argument")
            return None
        return "sensed", None
    allowed = [*params, vocab.NOTHING] if word.name == "holds" else list(params)
    if arg is None or arg.name not in allowed:
        given = "nothing" if arg is None else repr(arg.name)
        sink.error((arg or word).pos, f"{word.name}(...) of predicate {name!r} names "
                   f"{given}; it takes one of: {', '.join(allowed) or 'no parameter'}")
        return None
    return word.name, arg.name
