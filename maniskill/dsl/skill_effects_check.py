"""One check: an atomic skill's stages do what its contact mode and its symbolic
post-conditions say, in every mode.

From an arm that meets the skill's pre-conditions (holding its `held` role when a
pre-condition says so, else holding nothing), the stages' effects are applied and the
result compared with the contact mode (`establish` ends holding a role, `terminate` lets
go, `none` and `maintain` change nothing, `interaction` ends holding nothing) and with
each post-condition whose meaning is symbolic.
"""

from collections.abc import Mapping

from maniskill.dsl.diagnostic_sink import Problem
from maniskill.dsl.source_pos import SourcePos
from maniskill.dsl.symbolic_state import ArmFacts, apply_skill, truth
from maniskill.library import AtomicSkillDef, Predicate

_MEANS = {
    "establish": "its stages end holding one of its roles",
    "terminate": "its stages let go of what the arm holds",
    "none": "its stages leave what the arm holds and touches as it was",
    "maintain": "its stages leave what the arm holds and touches as it was",
    "interaction": "its stages end holding nothing",
}


def _start(skill: AtomicSkillDef, predicates: Mapping[str, Predicate], mode: str | None
           ) -> ArmFacts:
    """An arm that meets the skill's symbolic pre-conditions in `mode`."""
    for condition in skill.pre:
        predicate = predicates[condition.predicate]
        positive = condition.applies(mode) and not condition.negated
        if positive and predicate.symbolic == "holds" and predicate.subject not in (
            None, "nothing"
        ):
            assert predicate.subject is not None
            held = condition.args[predicate.params.index(predicate.subject)]
            return ArmFacts(holds=held, touches=held, closed=True)
    return ArmFacts(holds="", touches="", closed=False)


def check_skill_effects(skill: AtomicSkillDef, predicates: Mapping[str, Predicate],
                        contact_pos: SourcePos, post_pos: SourcePos) -> list[Problem]:
    """Every disagreement between `skill`'s stages and its contact mode or post-conditions,
    at the `contact:` field (`contact_pos`) or the `post:` field (`post_pos`)."""
    problems: list[Problem] = []
    objects = {r.name: r.name for r in skill.roles}
    for mode in skill.modes or (None,):
        before = _start(skill, predicates, mode)
        after, changes = apply_skill(before, skill, mode, objects)
        in_mode = f" in mode {mode!r}" if mode else ""
        agrees = {
            "establish": bool(after.holds) and after.holds in objects,
            "terminate": bool(before.holds) and after.holds == "",
            "none": (after.holds, after.touches) == (before.holds, before.touches),
            "maintain": (after.holds, after.touches) == (before.holds, before.touches),
            "interaction": after.holds == "",
        }[skill.contact]
        if not agrees:
            did = "; ".join(f"{text} at stage {stage!r}" for stage, text in changes) or (
                "no stage touches anything or moves the gripper")
            problems.append((contact_pos, f"contact mode {skill.contact!r} of {skill.name!r} "
                             f"means {_MEANS[skill.contact]}, but{in_mode} its stages do "
                             f"otherwise: {did}"))
            continue
        for condition in skill.post:
            if not condition.applies(mode):
                continue
            value = truth(predicates[condition.predicate], condition, objects,
                          {"acting": after}, "acting")
            if value is False:
                did = "; ".join(f"{text} at stage {stage!r}" for stage, text in changes) or (
                    "no stage changes what the arm holds or touches")
                problems.append((post_pos, f"post-condition {condition} of {skill.name!r} is "
                                 f"false after its own stages{in_mode}: {did}"))
    return problems
