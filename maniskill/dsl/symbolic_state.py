"""What the library's declarations mean over the execution state, symbolically.

Per arm: what it holds, what it is in contact with, whether its gripper is open. A
stage's effect is its `touches` field, then its `gripper` event; a predicate's meaning is
`holds(x)`, `holds(nothing)`, `pins(x)` or `sensed` (skills/predicates.skill). These are
the only definitions: `msf check` runs rules through them, the planner will, and the
runtime evaluates the same meanings from Φ (with the sensors' evidence for `holds`).

A fact nothing has set yet is unknown (None): a condition on it is what the caller must
provide (a Place needs the object already held), not an error.
"""

from collections.abc import Mapping
from dataclasses import dataclass, replace

from maniskill.dsl.vocabulary import NOTHING
from maniskill.library import AtomicSkillDef, ConditionDef, Predicate, StageDef

#: Placeholder of an unknown fact.
UNKNOWN = None


@dataclass(frozen=True)
class ArmFacts:
    """One arm: the object it `holds` ("" for nothing, None unknown), the object it
    `touches` ("" for nothing, None unknown), `closed` (None unknown)."""

    holds: str | None = UNKNOWN
    touches: str | None = UNKNOWN
    closed: bool | None = UNKNOWN

    @property
    def busy(self) -> bool:
        """Holding or in contact with something (known)."""
        return bool(self.holds) or bool(self.touches)


@dataclass(frozen=True)
class Event:
    """What a stage did, for the chain of an error: `step` (0-based in the rule), the call
    as written, the stage, the arm and the words."""

    step: int
    call: str
    stage: str
    arm: str
    text: str

    def __str__(self) -> str:
        return (f"step {self.step + 1} {self.call} {self.text} at stage {self.stage!r} "
                f"({self.arm} arm)")


def apply_stage(arm: ArmFacts, stage: StageDef, objects: Mapping[str, str]
                ) -> tuple[ArmFacts, list[str]]:
    """The arm after `stage`, with `objects` naming each role's object; and what changed,
    in words."""
    said: list[str] = []
    if stage.touches is not None:
        touched = "" if stage.touches == NOTHING else objects.get(stage.touches, stage.touches)
        if touched != arm.touches:
            if touched:
                said.append(f"touched {touched}")
            elif arm.touches:
                said.append(f"stopped touching {arm.touches}")
            arm = replace(arm, touches=touched)
    if stage.gripper == "close":
        held = arm.touches or ""
        said.append(f"closed on {held}" if held else "closed on nothing")
        arm = replace(arm, closed=True, holds=held)
    elif stage.gripper == "open":
        if arm.holds:
            said.append(f"let go of {arm.holds}")
        arm = replace(arm, closed=False, holds="", touches="")
    return arm, said


def apply_skill(arm: ArmFacts, skill: AtomicSkillDef, mode: str | None,
                objects: Mapping[str, str]) -> tuple[ArmFacts, list[tuple[str, str]]]:
    """The arm after every stage of `skill` in `mode`; (stage, words) of each change."""
    changes: list[tuple[str, str]] = []
    for stage in skill.stages_for(mode):
        arm, said = apply_stage(arm, stage, objects)
        changes.extend((stage.name, text) for text in said)
    return arm, changes


def truth(predicate: Predicate, condition: ConditionDef, objects: Mapping[str, str],
          arms: Mapping[str, ArmFacts], acting: str) -> bool | None:
    """The condition's value on `arms` with `acting` the arm doing the call (None: unknown,
    or only sensors can tell)."""
    if not predicate.is_symbolic:
        return None
    arm = arms[acting]
    subject = None
    if predicate.subject not in (None, NOTHING):
        index = predicate.params.index(predicate.subject)
        subject = objects.get(condition.args[index], condition.args[index])
    value: bool | None
    if predicate.symbolic == "holds":
        if arm.holds is UNKNOWN:
            value = None
        else:
            value = arm.holds == "" if subject is None else arm.holds == subject
    else:  # pins: an arm that does not hold the subject touches it
        others = [a for a in arms.values() if a.holds != subject]
        if any(a.touches == subject for a in others):
            value = True
        elif any(a.touches is UNKNOWN for a in others):
            value = None
        else:
            value = False
    if value is None:
        return None
    return not value if condition.negated else value
