"""The record a success predicate returns: what it measured, against which threshold."""

from dataclasses import dataclass

#: How `measured` is compared with `threshold` for the task to count as done.
COMPARISONS = (">=", "<=")


@dataclass(frozen=True)
class SuccessResult:
    """One predicate's verdict on one simulator state.

    `name` is the predicate's registry name, `measured` the value it read (in `unit`), and
    `passed` whether `measured <comparison> threshold` held (and, where `detail` says so, a
    side condition such as "the upper cone rests on the lower one"). `detail` says in words
    what was measured on which objects.
    """

    name: str
    passed: bool
    measured: float
    threshold: float
    unit: str
    comparison: str
    detail: str

    def __str__(self) -> str:
        verdict = "passed" if self.passed else "failed"
        return (f"{self.name} {verdict}: {self.measured:.4g} {self.unit} (needs "
                f"{self.comparison} {self.threshold:.4g} {self.unit}); {self.detail}")


def compare(measured: float, comparison: str, threshold: float) -> bool:
    """Whether `measured` `comparison` (">=" or "<=") `threshold`."""
    return measured >= threshold if comparison == ">=" else measured <= threshold
