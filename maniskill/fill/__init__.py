"""The semi-online stage: contract and skill agents fill skill schemas per object."""

from maniskill.fill.agent import Agent, AgentAnswer
from maniskill.fill.fill_request import FillRequest, Kappa
from maniskill.fill.filler import FillResult, fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.fill.program_filler import fill_program

__all__ = [
    "Agent",
    "AgentAnswer",
    "FillRequest",
    "FillResult",
    "Kappa",
    "OfflineAgent",
    "fill",
    "fill_program",
    "request_for_step",
]
