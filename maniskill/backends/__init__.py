"""Backends execute compiled steps on a robot: `mujoco` (simulation, in CI and on a laptop)
behind the one `Backend` protocol (`backends/backend.py`)."""

from maniskill.backends.backend import BACKENDS, Backend, ExecutionFailed, StepExecution

__all__ = ["BACKENDS", "Backend", "ExecutionFailed", "StepExecution"]
