"""Checks of verbs: each written verb not empty, and each verb naming one skill.

A verb is compared lower-cased with its spaces collapsed (`Pick  Up` is `pick up`), which
is also how the planner looks it up.
"""

from collections.abc import Sequence

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink


def _key(verb: str) -> str:
    return " ".join(verb.lower().split())


def read_verbs(f: ast.SkillField | None, sink: DiagnosticSink) -> tuple[str, ...]:
    """The verbs of a `verbs:` field, normalised and each once; an empty one goes to
    `sink`."""
    if f is None:
        return ()
    out: list[str] = []
    for value in f.values:
        text = _key(str(value))
        if not text:
            sink.error(f.pos, "a verb must not be empty")
        elif text not in out:
            out.append(text)
    return tuple(out)


def check_verb_owners(files: Sequence[ast.SourceFile], sink: DiagnosticSink) -> None:
    """Reports each verb that a skill shares with a skill declared before it."""
    owners: dict[str, str] = {}
    for file in files:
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
                key = _key(verb)
                first = owners.get(key)
                if first is not None and first != decl.name.name:
                    sink.error(pos, f"verb {key!r} of {decl.name.name!r} is already a verb of "
                               f"{first!r}; a verb must name one skill")
                else:
                    owners.setdefault(key, decl.name.name)
