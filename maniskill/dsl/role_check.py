"""Checks of a skill's roles: each one of `vocabulary.ROLES`, and each given once."""

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.library import RoleDef, unknown_name


def check_roles(roles: tuple[ast.Role, ...], owner: str, sink: DiagnosticSink
                ) -> tuple[RoleDef, ...]:
    """The valid roles of skill `owner`, in order; unknown and repeated ones go to `sink`."""
    out: list[RoleDef] = []
    seen: set[str] = set()
    for role in roles:
        if role.name.name not in vocab.ROLES:
            sink.error(role.name.pos, unknown_name("role", role.name.name, vocab.ROLES))
            continue
        if role.name.name in seen:
            sink.error(role.name.pos, f"duplicate role {role.name.name!r} of {owner!r}")
            continue
        seen.add(role.name.name)
        out.append(RoleDef(role.name.name, role.optional))
    return tuple(out)
