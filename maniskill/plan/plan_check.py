"""Plans checked against the execution state, as they are expanded (the paper's Φ used
before execution).

The planner's calls are expanded step by step through the library's symbolic meanings
(`maniskill.dsl.symbolic_state`, the same ones `msf check` and the runtime use), from a
robot with both arms empty and every object on the table:

- A step that needs an object held that no arm holds, in a call that takes it somewhere
  ("put X into Y" with X on the table: the phrasing implies taking it first), gets a Pick
  of it inserted before its call; "release X" of an X no arm holds is refused.
- A grasp of an object an arm already holds is kept out when that grasp was made for at
  least what the later steps declare they need of this one; otherwise a call of the
  put-down skill (the library's `PutDown`: set it back down where it was taken, let go)
  is inserted before its call, and the object is grasped again.
- Any other step whose symbolic pre-condition is false, or that finds no free arm,
  refuses the plan with the step, the predicate and why.

Every atomic step is given the state it leaves (`msf plan --json`).
"""

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace

from maniskill.dsl.symbolic_state import ArmFacts, apply_skill, truth
from maniskill.library import NeedDef, SkillLibrary
from maniskill.plan.plan_errors import ImpossiblePlan
from maniskill.plan.program import AtomicStep, SkillCall

#: The two arms, as a plan names them (the compiler picks left or right later).
PLAN_ARMS = ("first", "second")

Expand = Callable[[list[SkillCall], int], Iterable[AtomicStep]]


@dataclass(frozen=True)
class CheckedPlan:
    """The calls (with any Pick inserted), the atomic steps to run, and the state each step
    leaves: arm → {"holds": object or None, "touches": object or None}."""

    calls: tuple[SkillCall, ...]
    atomic: tuple[AtomicStep, ...]
    states: tuple[Mapping[str, Mapping[str, str | None]], ...]


def _snapshot(arms: Mapping[str, ArmFacts]) -> dict[str, dict[str, str | None]]:
    return {a: {"holds": f.holds or None, "touches": f.touches or None} for a, f in arms.items()}


class _PlanRun:
    """One plan being checked: the arms' facts and what each held object was grasped for."""

    def __init__(self, library: SkillLibrary, instruction: str) -> None:
        self.library = library
        self.instruction = instruction
        self.arms = {a: ArmFacts(holds="", touches="", closed=False) for a in PLAN_ARMS}
        self.grasped_for: dict[str, frozenset[NeedDef]] = {}
        self.atomic: list[AtomicStep] = []
        self.states: list[dict[str, dict[str, str | None]]] = []

    def holder(self, name: str | None) -> str | None:
        return next((a for a, f in self.arms.items() if name and f.holds == name), None)

    def needs_holding(self, step: AtomicStep) -> bool:
        """Whether `step` needs its held object in a gripper (a symbolic `holds(x)`)."""
        skill = self.library.atomic_skill(step.skill)
        for condition in skill.pre:
            predicate = self.library.predicates[condition.predicate]
            if (condition.applies(step.mode) and not condition.negated
                    and predicate.symbolic == "holds" and predicate.subject != "nothing"):
                return True
        return False

    def must_set_down(self, step: AtomicStep) -> bool:
        """Whether `step` grasps an object an arm holds, by a grasp the one it holds does
        not meet (what the later steps need of it)."""
        skill = self.library.atomic_skill(step.skill)
        if skill.contact != "establish" or step.held is None or self.holder(step.held) is None:
            return False
        return not self._needs(step) <= self.grasped_for.get(step.held, frozenset())

    def _needs(self, step: AtomicStep) -> frozenset[NeedDef]:
        if step.meta is None:
            return frozenset()
        return frozenset(self.library.needs_before(step.meta, step.index))

    def _refuse(self, number: int, step: AtomicStep, why: str) -> ImpossiblePlan:
        what = step.held or step.target
        return ImpossiblePlan(self.instruction, f"step {number} ({step.skill} of {what}) "
                                                f"cannot run: {why}")

    def run(self, step: AtomicStep) -> None:
        """Checks `step` against the state and applies it (raises ImpossiblePlan)."""
        skill = self.library.atomic_skill(step.skill)
        objects = {k: v for k, v in (("held", step.held), ("target", step.target)) if v}
        own = step.held  # what the step acts on in a gripper (a Press acts on its target)
        holder = self.holder(own)
        number = len(self.atomic)
        if skill.contact == "establish" and holder is not None:
            if not self.must_set_down(step):
                return  # already held as the later steps need it: the grasp is kept out
            # check_plan sets it down before a call that grasps it so; here the call
            # grasped it itself, or the library has no put-down skill.
            raise self._refuse(number, step, f"the {holder} arm already holds {own}, by a "
                                             "grasp that does not meet what the later steps "
                                             "need, and nothing sets it down first")
        acting = holder or next((a for a, f in self.arms.items() if not f.busy), None)
        if acting is None:
            busy = "; ".join(f"the {a} arm {'holds' if f.holds else 'touches'} "
                             f"{f.holds or f.touches}" for a, f in self.arms.items())
            raise self._refuse(number, step, f"no free arm ({busy})")
        for condition in (c for c in skill.pre if c.applies(step.mode)):
            predicate = self.library.predicates[condition.predicate]
            if truth(predicate, condition, objects, self.arms, acting) is False:
                shown = ", ".join(objects.get(a, a) for a in condition.args)
                said = f"{'not ' if condition.negated else ''}{condition.predicate}({shown})"
                state = "; ".join(f"the {a} arm holds {f.holds or 'nothing'}"
                                  for a, f in self.arms.items())
                raise self._refuse(number, step, f"{said} is false ({predicate.definition()}"
                                   f"): {state}")
        self.arms[acting], _ = apply_skill(self.arms[acting], skill, step.mode, objects)
        if skill.contact == "establish" and own:
            self.grasped_for[own] = self._needs(step)
        self.atomic.append(step)
        self.states.append(_snapshot(self.arms))


def check_plan(instruction: str, calls: list[SkillCall], library: SkillLibrary,
               expand: Expand, take: str | None, put_down: str | None) -> CheckedPlan:
    """`calls` expanded by `expand(calls, first call number)` and checked (see the module
    docstring); `take` is the skill that takes an object first, `put_down` the one that
    sets a held object down before it is grasped again (None: none is inserted).

    Raises:
        ImpossiblePlan: a step no state the plan reaches allows (the step, the predicate,
            why).
    """
    plan = _PlanRun(library, instruction)
    kept: list[SkillCall] = []
    pending = list(calls)
    while pending:
        call = pending.pop(0)
        steps = list(expand([call], len(kept)))
        first = steps[0] if steps else None
        if (first is not None and first.held and call.target is not None
                and plan.needs_holding(first) and plan.holder(first.held) is None
                and take is not None and call.skill != take):
            # "put X into Y" with X on the table: take it first.
            pending[:0] = [SkillCall(take, first.held, None, call.hints), call]
            continue
        regrasp = next((s for s in steps if plan.must_set_down(s)), None)
        if regrasp is not None and put_down is not None:
            # Held by a grasp the call's steps cannot use: set it down, grasp it again.
            pending[:0] = [SkillCall(put_down, regrasp.held, None, ()), call]
            continue
        kept.append(call)
        for step in steps:
            plan.run(replace(step, call=len(kept) - 1))
    return CheckedPlan(tuple(kept), tuple(plan.atomic), tuple(plan.states))
