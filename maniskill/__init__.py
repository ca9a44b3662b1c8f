"""ManiSkillFormer: a declarative skill compiler for demonstration-free manipulation."""

from maniskill.exceptions import ManiskillError

__all__ = ["ManiskillError", "__version__"]

__version__ = "0.1.0"
