"""Long-horizon success: a sequence of predicates, each reached in order.

`Sequence.evaluate` checks every step on one state (enough when all goals persist, as
"six objects in the box"); `SuccessProgress` follows an episode: call `advance(world)` after
each step (or every control period) and it latches each step once it has held after the
ones before it, so "the lego in the cup, then the cup poured into the box" counts the
first goal even when the second undoes it. A one-step progress latches any predicate, e.g.
a push button that springs back after the press.
"""

from dataclasses import dataclass
from typing import TYPE_CHECKING

from maniskill.sim.success.success_predicate import SuccessPredicate
from maniskill.sim.success.success_result import SuccessResult, compare

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene


@dataclass(frozen=True)
class Sequence:
    """The `steps`, in order. Measures how many steps hold now [steps]; passes when all do."""

    steps: tuple[SuccessPredicate, ...]

    @property
    def name(self) -> str:
        """Its registry name."""
        return "sequence"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: a step reads what the world lacks."""
        results = [step.evaluate(world) for step in self.steps]
        held = sum(r.passed for r in results)
        failed = [f"{k + 1}: {r}" for k, r in enumerate(results) if not r.passed]
        return SuccessResult(self.name, compare(held, ">=", len(self.steps)), float(held),
                             float(len(self.steps)), "steps", ">=",
                             "; ".join(failed) if failed else "every step holds")


@dataclass(frozen=True)
class SuccessProgress:
    """How far an episode got through `steps`: the first `done` have held, in order, and
    `results` are their verdicts when they first did."""

    steps: tuple[SuccessPredicate, ...]
    done: int = 0
    results: tuple[SuccessResult, ...] = ()

    @classmethod
    def start(cls, predicate: SuccessPredicate) -> "SuccessProgress":
        """A fresh progress through `predicate` (a `Sequence`'s steps, or the one step)."""
        steps = predicate.steps if isinstance(predicate, Sequence) else (predicate,)
        return cls(steps)

    def advance(self, world: "BuiltScene") -> "SuccessProgress":
        """The progress after looking at `world` now: the next steps that hold, in order.

        Raises:
            PredicateWorldError: a step reads what the world lacks.
        """
        done, results = self.done, list(self.results)
        while done < len(self.steps):
            result = self.steps[done].evaluate(world)
            if not result.passed:
                break
            results.append(result)
            done += 1
        return SuccessProgress(self.steps, done, tuple(results))

    def result(self) -> SuccessResult:
        """The episode's verdict so far: steps reached [steps] against all of them."""
        total = len(self.steps)
        detail = (f"next: step {self.done + 1}, {self.steps[self.done].name}"
                  if self.done < total else "every step reached in order")
        return SuccessResult("sequence", self.done >= total, float(self.done), float(total),
                             "steps", ">=", detail)
