"""One check: what a skill declares it needs of the grasp before it can be given there.

In every rule, each step that establishes contact (a grasp) receives the needs of the
later steps on the same object (`SkillLibrary.needs_before`'s rule); every keypoint a need
describes must be one of that grasp's contract keypoints on the object it takes, and a
need's normal must fall on a normal the grasp's contract leaves open (`?`).
"""

from collections.abc import Mapping, Sequence

from maniskill.dsl.diagnostic_sink import Problem
from maniskill.library import AtomicSkillDef, Blank, CallDef


def check_needs(rule: str, steps: Sequence[CallDef], atomic: Mapping[str, AtomicSkillDef]
                ) -> list[Problem]:
    """Every need of a later step in `rule` that the grasp before it cannot meet."""
    problems: list[Problem] = []
    reported: set[tuple[str, str, str]] = set()
    for index, step in enumerate(steps):
        grasp = atomic[step.skill]
        if grasp.contact != "establish" or not grasp.roles:
            continue
        taken = dict(step.bindings).get(grasp.roles[0].name)
        labels = [k.label for k in grasp.contract.keypoints if k.role == grasp.roles[0].name]
        for later in steps[index + 1:]:
            callee = atomic[later.skill]
            bindings = dict(later.bindings)
            for need in callee.needs:
                if need.mode not in (None, later.mode) or bindings.get(need.role) != taken:
                    continue
                key = (need.skill, need.name, grasp.name)
                if key in reported:
                    continue
                missing = [k for k, _ in need.keypoints if k not in labels]
                if missing:
                    reported.add(key)
                    problems.append((need.pos, f"need {need.name!r} of {need.skill!r} (before "
                                     f"it in {rule}: {step}) describes keypoint "
                                     f"{', '.join(map(repr, missing))}, which {grasp.name}'s "
                                     f"contract lacks on {grasp.roles[0].name}; its keypoints: "
                                     f"{', '.join(labels) or 'none'}"))
                elif need.normal is not None and not isinstance(grasp.contract.normal.constraint,
                                                                Blank):
                    reported.add(key)
                    problems.append((need.pos, f"need {need.name!r} of {need.skill!r} asks "
                                     f"for a {need.normal} normal, but {grasp.name}'s contract "
                                     f"fixes it ({grasp.contract.normal.constraint}) in {rule}"))
            if callee.contact == "terminate" and callee.roles and \
                    bindings.get(callee.roles[0].name) == taken:
                break
    return problems
