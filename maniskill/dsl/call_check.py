"""Checks of one call in a rule: its arguments read as roles of the caller and a mode of
the callee, as many roles as the callee takes, and no optional role passed to a required
one.

How a written argument is read as a role or a mode is `read_call_arguments`, in one place.
"""

import difflib
from collections.abc import Mapping
from dataclasses import dataclass

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.library import CallDef, RoleDef, unknown_name


@dataclass(frozen=True)
class CallArguments:
    """A call's arguments as read: the caller's roles passed, in order, the mode given
    (None: none), and whether every argument was valid."""

    roles: tuple[ast.Ident, ...]
    mode: str | None
    ok: bool


def check_call(call: ast.Call, callee: ast.AtomicSkill | ast.MetaSkill,
               caller_roles: Mapping[str, RoleDef], caller: str, sink: DiagnosticSink
               ) -> CallDef | None:
    """The call of `callee` in rule `caller` (with `caller_roles`), or None if it has a
    problem; its mode is the callee's first where none is given."""
    callee_roles = [
        RoleDef(r.name.name, r.optional) for r in callee.roles if r.name.name in vocab.ROLES
    ]
    modes: tuple[str, ...] = ()
    if isinstance(callee, ast.AtomicSkill):
        f = callee.get("modes")
        modes = tuple(v.name for v in f.values if isinstance(v, ast.Ident)) if f else ()
    arguments = read_call_arguments(call, modes, caller_roles, caller, sink)
    if not _check_arity(call, callee_roles, len(arguments.roles), sink) or not arguments.ok:
        return None
    ok = True
    bindings: list[tuple[str, str]] = []
    for param, word in zip(callee_roles, arguments.roles, strict=False):
        if caller_roles[word.name].optional and not param.optional:
            sink.error(word.pos, f"optional role '{word.name}?' of {caller!r} is passed to "
                       f"required role {param.name!r} of {call.skill.name!r}")
            ok = False
        bindings.append((param.name, word.name))
    mode = arguments.mode
    if mode is None and modes:
        mode = modes[0]
    return CallDef(call.skill.name, tuple(bindings), mode) if ok else None


def read_call_arguments(call: ast.Call, modes: tuple[str, ...],
                        caller_roles: Mapping[str, RoleDef], caller: str,
                        sink: DiagnosticSink) -> CallArguments:
    """Reads each argument of `call` as a role of the caller, a mode of the callee (one of
    `modes`, written `@mode`) or both (`@mode role`), reporting those that are neither.

    The syntax says which is which: a mode carries its `@`. A mode written without it (the
    older syntax) is reported, with the fix `msf fmt` makes.
    """
    role_args: list[ast.Ident] = []
    mode: str | None = None
    ok = True
    for arg in call.args:
        role_word: ast.Ident | None
        if arg.marked:
            mode_word, role_word = arg.first, arg.second
        elif arg.second is not None or (arg.first.name not in caller_roles
                                        and arg.first.name in modes):
            sink.error(arg.first.pos, f"mode {arg.first.name!r} of {call.skill.name!r} is "
                       f"written '@{arg.first.name}' (msf fmt adds the '@')")
            ok = False
            continue
        elif arg.first.name in caller_roles or arg.first.name in vocab.ROLES:
            mode_word, role_word = None, arg.first
        else:
            mode_word, role_word = arg.first, None
        if mode_word is not None:
            if mode_word.name not in modes:
                known = list(modes)
                if role_word is None:
                    close = difflib.get_close_matches(mode_word.name, [*known, *caller_roles],
                                                      n=1)
                    hint = f" (did you mean {close[0]!r}?)" if close else ""
                    sink.error(mode_word.pos, f"{mode_word.name!r}{hint} is neither a role of "
                               f"{caller!r} ({', '.join(caller_roles) or 'none'}) nor a mode "
                               f"of {call.skill.name!r} ({', '.join(known) or 'none'})")
                else:
                    sink.error(mode_word.pos, unknown_name("mode", mode_word.name, known,
                                                           f"of {call.skill.name!r}"))
                ok = False
            elif mode is not None:
                sink.error(mode_word.pos, f"{call.skill.name!r} is given two modes")
                ok = False
            else:
                mode = mode_word.name
        if role_word is not None:
            if role_word.name not in caller_roles:
                sink.error(role_word.pos, f"{role_word.name!r} is not a role of {caller!r}; "
                           f"its roles: {', '.join(caller_roles) or 'none'}")
                ok = False
            role_args.append(role_word)
    return CallArguments(tuple(role_args), mode, ok)


def _check_arity(call: ast.Call, callee_roles: list[RoleDef], given: int,
                 sink: DiagnosticSink) -> bool:
    """Whether `given` role arguments are as many as the callee takes (reported if not)."""
    required = sum(1 for r in callee_roles if not r.optional)
    if required <= given <= len(callee_roles):
        return True
    spelled = ", ".join(r.name + ("?" if r.optional else "") for r in callee_roles)
    count = str(required) if required == len(callee_roles) else (
        f"{required} to {len(callee_roles)}")
    sink.error(call.skill.pos, f"{call.skill.name!r} takes {count} role argument"
               f"{'s' if len(callee_roles) != 1 else ''} ({spelled}), got {given}")
    return False
