"""The expansion of rules into atomic calls: a call of another rule stands for that
rule's expansion, its role bindings composed with the call's.

Both functions take checked rules whose calls all name known skills, and no cycle.
"""

from collections.abc import Mapping

from maniskill.dsl import ast
from maniskill.dsl.source_pos import SourcePos
from maniskill.library import AtomicSkillDef, CallDef

#: The checked calls of each rule, by rule name.
RuleBodies = Mapping[str, tuple[CallDef, ...]]


def expand_rule(name: str, bodies: RuleBodies, atomic: Mapping[str, AtomicSkillDef]
                ) -> tuple[CallDef, ...]:
    """Rule `name`'s atomic calls, in order."""
    return tuple(step for call in bodies[name] for step in _steps(call, bodies, atomic))


def expand_rule_positioned(rule: ast.MetaSkill, bodies: RuleBodies,
                           atomic: Mapping[str, AtomicSkillDef]
                           ) -> list[tuple[CallDef, SourcePos]]:
    """`rule`'s atomic calls, each at the position of its call in that rule (a call of
    another rule stands for all its steps)."""
    return [
        (step, written.pos)
        for call, written in zip(bodies[rule.name.name], rule.body, strict=True)
        for step in _steps(call, bodies, atomic)
    ]


def _steps(call: CallDef, bodies: RuleBodies, atomic: Mapping[str, AtomicSkillDef]
           ) -> tuple[CallDef, ...]:
    """A call of an atomic skill itself; a call of a rule, that rule's atomic calls with
    our bindings composed with theirs."""
    if call.skill in atomic:
        return (call,)
    outer = dict(call.bindings)
    return tuple(
        CallDef(inner.skill, tuple((param, outer[arg]) for param, arg in inner.bindings
                                   if arg in outer), inner.mode)
        for inner in expand_rule(call.skill, bodies, atomic)
    )
