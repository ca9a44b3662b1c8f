"""The planner's output: the calls of an instruction and their atomic steps."""

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class SkillCall:
    """One skill-object call, the paper's (s_i, X_i) with the call's hints."""

    skill: str
    held: str | None
    target: str | None
    hints: tuple[str, ...] = ()

    def as_dict(self) -> dict[str, Any]:
        """The JSON form of docs/planner.md."""
        return {
            "skill": self.skill,
            "held": self.held,
            "target": self.target,
            "hints": list(self.hints),
        }


@dataclass(frozen=True)
class AtomicStep:
    """An atomic skill to run, knowing where it came from.

    `call` is the index of the call it came from, `meta` that call's meta skill
    (None for a call of an atomic skill), `index` its position inside the meta
    skill, `mode` the mode the rule chose, `downstream` the atomic skills that
    follow it in the same meta skill (what joint generation conditions on).
    """

    skill: str
    held: str | None
    target: str | None
    hints: tuple[str, ...]
    call: int
    meta: str | None
    index: int
    mode: str | None
    downstream: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        """The JSON form of docs/planner.md."""
        return {
            "skill": self.skill,
            "held": self.held,
            "target": self.target,
            "hints": list(self.hints),
            "call": self.call,
            "meta": self.meta,
            "index": self.index,
            "mode": self.mode,
            "downstream": list(self.downstream),
        }


@dataclass(frozen=True)
class Program:
    """An instruction's calls, in clause order, and their expansion into atomic steps."""

    instruction: str
    calls: tuple[SkillCall, ...]
    atomic: tuple[AtomicStep, ...]
    # The state each atomic step leaves, symbolically: arm → what it holds and touches.
    states: tuple[Mapping[str, Mapping[str, str | None]], ...] = ()

    def as_dict(self) -> dict[str, Any]:
        """`{"calls": [...], "atomic": [...]}` as `msf plan --json` prints it, each atomic
        step with the state it leaves."""
        atomic = [a.as_dict() for a in self.atomic]
        for step, state in zip(atomic, self.states, strict=False):
            step["state_after"] = {arm: dict(facts) for arm, facts in state.items()}
        return {"calls": [c.as_dict() for c in self.calls], "atomic": atomic}
