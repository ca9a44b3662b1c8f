"""Pick-and-place success: the object lies in (or on) the target container."""

from dataclasses import dataclass
from typing import TYPE_CHECKING

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.container_hollow import ContainerHollow, hollow_of
from maniskill.sim.success.success_errors import PredicateWorldError
from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import body_frame, centre_of_mass, instance

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene

#: The object's centre of mass must be at most this far [m] from the target's hollow
#: (negative distances are inside): it must be inside.
IN_TARGET_DISTANCE = 0.0


def target_hollow(world: "BuiltScene", predicate: str, target: str) -> ContainerHollow:
    """The hollow of scene object `target`.

    Raises:
        PredicateWorldError: no such object, or it is not a container.
    """
    spec = load_object_library().get(instance(world, predicate, target).object)
    hollow = hollow_of(spec)
    if hollow is None:
        raise PredicateWorldError(predicate, f"container '{target}'", (
            i.id for i in world.instances
            if hollow_of(load_object_library().get(i.object)) is not None))
    return hollow


@dataclass(frozen=True)
class InTarget:
    """`object` (a scene id) is in container `target`: its centre of mass lies inside the
    target's hollow (docs/scenes.md), whatever the target's pose.

    Measures the signed distance [m] from the centre of mass to the hollow (negative inside);
    passes at ≤ 0 m.
    """

    object: str
    target: str

    @property
    def name(self) -> str:
        """Its registry name."""
        return "in_target"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: either object is missing, or the target is not a
        container."""
        hollow = target_hollow(world, self.name, self.target)
        centre = centre_of_mass(world, instance(world, self.name, self.object).bodies)
        origin, rotation = body_frame(world, self.target)
        local = rotation.T @ (centre - origin)
        distance = float(hollow.signed_distance(local)[0])
        return SuccessResult(self.name, compare(distance, "<=", IN_TARGET_DISTANCE), distance,
                             IN_TARGET_DISTANCE, "m", "<=",
                             f"centre of mass of '{self.object}' to the hollow of "
                             f"'{self.target}' (negative: inside)")
