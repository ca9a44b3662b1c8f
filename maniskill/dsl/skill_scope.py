"""What the checks of an atomic skill's parts see of the skill they belong to."""

from dataclasses import dataclass

from maniskill.dsl import ast


@dataclass(frozen=True)
class SkillScope:
    """An atomic skill's name, its valid roles and modes (in order), and the contract
    declared for it (None: it has none)."""

    skill: str
    roles: tuple[str, ...]
    modes: tuple[str, ...]
    contract: ast.Contract | None

    def roles_listed(self) -> str:
        """The roles as messages list them: `held, target`, or `none`."""
        return ", ".join(self.roles) if self.roles else "none"
