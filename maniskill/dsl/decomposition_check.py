"""One check: a rule's steps can follow each other.

Each meta skill's expansion is run through the symbolic state (`symbolic_state`): one arm
does every call of a `single` rule; in a `dual` one a call on an object an arm holds goes
to that arm, any other to the first arm neither holding nor touching anything. A step
whose pre-condition the steps before it leave false is reported at its call in the rule,
with the chain of effects that made it so. What an arm holds before the rule is unknown: a
condition on it is what the rule needs from its caller, not an error; no arm pins anything
for the rule before it begins.
"""

from collections.abc import Mapping, Sequence
from dataclasses import replace

from maniskill.dsl.diagnostic_sink import Problem
from maniskill.dsl.source_pos import SourcePos
from maniskill.dsl.symbolic_state import ArmFacts, Event, apply_skill, truth
from maniskill.library import AtomicSkillDef, CallDef, ConditionDef, Predicate

#: The arms of a rule, by how many it may use, as messages name them.
RULE_ARMS = {"single": ("its",), "dual": ("the first", "the second")}


def _assume(arm: ArmFacts, predicate: Predicate, condition: ConditionDef,
            objects: Mapping[str, str]) -> ArmFacts:
    """The arm as a condition on unknown facts takes it to be (the caller provides it)."""
    if predicate.symbolic != "holds" or condition.negated:
        return arm
    if predicate.subject == "nothing":
        return replace(arm, holds="")
    assert predicate.subject is not None
    held = objects[condition.args[predicate.params.index(predicate.subject)]]
    return replace(arm, holds=held, touches=held, closed=True)


def _chain(events: Sequence[Event], subject: str | None, arm: str | None) -> str:
    """The events about `subject` or done by `arm` (both None: every event)."""
    relevant = [e for e in events if (subject is None and arm is None)
                or (subject and subject in e.text) or e.arm == arm]
    return "; ".join(str(e) for e in relevant) or "no step before it changes that"


def _acting(arms: Mapping[str, ArmFacts], objects: Mapping[str, str],
            skill: AtomicSkillDef) -> str | None:
    """The arm that does a call: a rule's only arm; else the one holding the call's
    object, else the first free one (None: there is none)."""
    if len(arms) == 1:
        return next(iter(arms))
    own = objects.get(skill.roles[0].name) if skill.roles else None
    for name, facts in arms.items():
        if own and facts.holds == own:
            return name
    return next((name for name, facts in arms.items() if not facts.busy), None)


def check_decomposition(rule: str, arms: str, steps: Sequence[tuple[CallDef, SourcePos]],
                        atomic: Mapping[str, AtomicSkillDef],
                        predicates: Mapping[str, Predicate]) -> list[Problem]:
    """The first step of `rule` (its atomic `steps`, each at its call's position in the
    rule) that cannot follow the ones before it, or none."""
    state = {name: ArmFacts(touches="") for name in RULE_ARMS[arms]}
    events: list[Event] = []
    for number, (call, pos) in enumerate(steps):
        skill = atomic[call.skill]
        objects = dict(call.bindings)
        acting = _acting(state, objects, skill)
        where = f"in {rule}: step {number + 1} {call}"
        if acting is None:
            busy = "; ".join(
                f"{n} arm {'holds ' + f.holds if f.holds else 'touches ' + str(f.touches)}"
                for n, f in state.items())
            return [(pos, f"{where} has no free arm: {busy}; {_chain(events, None, None)}")]
        for condition in (c for c in skill.pre if c.applies(call.mode)):
            predicate = predicates[condition.predicate]
            value = truth(predicate, condition, objects, state, acting)
            if value is False:
                subject = None
                if predicate.subject not in (None, "nothing"):
                    subject = objects.get(condition.args[predicate.params.index(
                        predicate.subject)])
                shown = ConditionDef(condition.predicate,
                                     tuple(objects.get(a, a) for a in condition.args),
                                     condition.negated)
                return [(pos, f"{where} needs {shown} ({predicate.definition()}), which the "
                         f"steps before it leave false: {_chain(events, subject, acting)}")]
            if value is None:
                state[acting] = _assume(state[acting], predicate, condition, objects)
        state[acting], changes = apply_skill(state[acting], skill, call.mode, objects)
        events.extend(Event(number, str(call), stage, acting, text) for stage, text in changes)
    return []
