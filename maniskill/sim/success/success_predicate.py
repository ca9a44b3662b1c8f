"""What every success predicate is: a frozen record of its parameters (scene object ids)
with `evaluate(world) -> SuccessResult`, reading the simulator through `world_state`."""

from typing import TYPE_CHECKING, Protocol

from maniskill.sim.success.success_result import SuccessResult

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene


class SuccessPredicate(Protocol):
    """A task's goal test on one simulator state."""

    @property
    def name(self) -> str:
        """Its registry name."""
        ...

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """The verdict on `world`'s current state.

        Raises:
            PredicateWorldError: the world lacks an object, joint or flex it reads.
        """
        ...
