"""What a command that takes an instruction to a scene was asked (`msf run`, `msf ground`):
the fields both share."""

from dataclasses import dataclass
from pathlib import Path

from maniskill.fill.filler import DEFAULT_ROOT


@dataclass(frozen=True)
class TaskRequest:
    """The instruction, scene (a shipped name or a file), layout seed, grounder, agent (its
    name), ablation (`none`, `a1`: the grounder is not shown the contract, `a2`: each step
    filled without its meta-skill context) and where filled artifacts are cached."""

    instruction: str
    scene: str = "tabletop"
    seed: int = 0
    grounder: str = "oracle"
    agent_name: str = "offline"
    ablation: str = "none"
    artifacts: Path = DEFAULT_ROOT
