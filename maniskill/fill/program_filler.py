"""Fills every atomic step of a planned program (the paper's p^c)."""

from collections.abc import Callable
from pathlib import Path

from maniskill.fill.agent import Agent
from maniskill.fill.filler import DEFAULT_ROOT, FillResult, fill, request_for_step
from maniskill.library import SkillLibrary
from maniskill.plan.program import AtomicStep, Program


def step_request_args(step: AtomicStep) -> tuple[str, str | None]:
    """(the object the step acts on, its target): a step without a held object acts
    on its target (Press(target))."""
    if step.held is not None:
        return step.held, step.target
    assert step.target is not None, step
    return step.target, None


def fill_program(
    program: Program,
    library: SkillLibrary,
    agent: Agent,
    root: Path = DEFAULT_ROOT,
    ablation: str = "none",
    progress: Callable[[int, AtomicStep, FillResult], None] | None = None,
    refill: bool = False,
) -> list[FillResult]:
    """One FilledSkill per atomic step, in order (cache hits reuse files; `refill`: fill
    every step again, overwriting what is on disk).

    Raises:
        FillError: a step could not be filled (the message names it).
    """
    results: list[FillResult] = []
    for number, step in enumerate(program.atomic):
        obj, target = step_request_args(step)
        request = request_for_step(
            library,
            step.skill,
            obj,
            meta=step.meta,
            index=step.index if step.meta else None,
            target=target,
            mode=step.mode,
            hints=step.hints,
            ablation=ablation,
        )
        result = fill(request, library, agent, root, refill)
        results.append(result)
        if progress is not None:
            progress(number, step, result)
    return results
