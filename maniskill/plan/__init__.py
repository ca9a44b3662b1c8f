"""The rule-based planner: instruction → skill-object calls → atomic steps."""

from maniskill.plan.planner import plan_instruction
from maniskill.plan.program import AtomicStep, Program, SkillCall

__all__ = ["AtomicStep", "Program", "SkillCall", "plan_instruction"]
