"""The agent protocol of the paper's equation (2): a contract agent, then a skill agent.

`fill_contract(skill, request)` fills the contract's `?` slots (keypoint
descriptions, the normal constraint); `fill_skill(skill, contract, request)`
fills the template's (each stage's offset and tolerance class, blank
parameters), seeing the filled contract. Both return the whole part (fixed
fields copied), in the shape of the FilledSkill schema's `SKILL.contract` and
`SKILL.template`.
"""

from dataclasses import dataclass, field
from typing import Any, Protocol

from maniskill.fill.fill_request import FillRequest
from maniskill.library import AtomicSkillDef, SkillLibrary


@dataclass(frozen=True)
class AgentAnswer:
    """One agent's filled part, the tokens it cost, and notes for provenance."""

    data: dict[str, Any]
    tokens: int = 0
    notes: tuple[str, ...] = ()
    facts: dict[str, str] = field(default_factory=dict)


class Agent(Protocol):
    """A pair of agents (contract, skill) behind one name and model."""

    @property
    def name(self) -> str:
        """The agent's name in provenance (`offline`, `anthropic`)."""
        ...

    @property
    def model(self) -> str | None:
        """The model behind it, if any."""
        ...

    def fill_contract(self, skill: AtomicSkillDef, request: FillRequest) -> AgentAnswer:
        """The filled contract of `skill` for the request's object and context."""
        ...

    def fill_skill(
        self,
        skill: AtomicSkillDef,
        contract: dict[str, Any],
        request: FillRequest,
        library: SkillLibrary,
    ) -> AgentAnswer:
        """The filled template of `skill`, seeing the filled `contract`."""
        ...

    def prompt_digest(self, skill: AtomicSkillDef, request: FillRequest) -> str:
        """`sha256:...` of everything the agent is given for this request."""
        ...
