"""Errors of the planner: each names the span of the instruction and its column."""

import difflib

from maniskill.exceptions import PlanError


class InstructionError(PlanError):
    """A problem at a span of the instruction (1-based `column`)."""

    def __init__(self, instruction: str, column: int, span: str, message: str) -> None:
        self.instruction = instruction
        self.column = column
        self.span = span
        self.reason = message
        super().__init__(f"column {column}: {message}")

    def render(self) -> str:
        """The message, then the instruction with a caret under the span."""
        caret = " " * (self.column - 1) + "^" * max(1, len(self.span))
        return f"error: {self}\n    {self.instruction}\n    {caret}"


class UnknownVerb(InstructionError):
    """A clause that does not start with a verb any skill declares."""

    def __init__(self, instruction: str, column: int, word: str, known: list[str]) -> None:
        self.known = known
        close = difflib.get_close_matches(word, known, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        super().__init__(
            instruction,
            column,
            word,
            f"unknown verb {word!r}{hint}; known verbs: {', '.join(known)}",
        )


class UnparsableSpan(InstructionError):
    """Words the instruction grammar does not accept where they stand."""


class MissingArgument(InstructionError):
    """A call without an object or a destination its skill needs."""


class ImpossiblePlan(PlanError):
    """A plan no robot could run: a step whose pre-condition the steps before it leave
    false (as the library's symbolic meanings say), or with no free arm."""

    def __init__(self, instruction: str, reason: str) -> None:
        self.instruction = instruction
        self.reason = reason
        super().__init__(f"the plan of {instruction!r} is refused: {reason}")
