"""Pouring success: at least 80 % of a bead cup's beads lie in the target container."""

from dataclasses import dataclass
from typing import TYPE_CHECKING

from maniskill.sim.objects.fixture_mjcf import bead_body
from maniskill.sim.objects.fixture_spec import BeadsSpec
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.in_target_predicate import target_hollow
from maniskill.sim.success.success_errors import PredicateWorldError
from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import body_centres, body_frame, instance

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene

#: The fraction of beads that must end in the target (the issue's 80 %).
BEADS_FRACTION = 0.8


@dataclass(frozen=True)
class BeadsInTarget:
    """The beads of bead cup `object` were poured into container `target`.

    Measures the fraction of beads whose centre lies inside the target's hollow; passes at
    ≥ 0.8.
    """

    object: str
    target: str

    @property
    def name(self) -> str:
        """Its registry name."""
        return "beads_in_target"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: an object is missing, `object` holds no beads, or
        the target is not a container."""
        spec = load_object_library().get(instance(world, self.name, self.object).object)
        beads = spec.fixture
        if not isinstance(beads, BeadsSpec):
            raise PredicateWorldError(self.name, f"beads in '{self.object}'", (
                i.id for i in world.instances
                if isinstance(load_object_library().get(i.object).fixture, BeadsSpec)))
        hollow = target_hollow(world, self.name, self.target)
        centres = body_centres(world, tuple(bead_body(self.object, k)
                                            for k in range(beads.count)))
        origin, rotation = body_frame(world, self.target)
        inside = hollow.signed_distance((centres - origin) @ rotation) <= 0.0
        fraction = float(inside.mean())
        return SuccessResult(self.name, compare(fraction, ">=", BEADS_FRACTION), fraction,
                             BEADS_FRACTION, "fraction", ">=",
                             f"{int(inside.sum())} of {beads.count} beads of '{self.object}' "
                             f"inside '{self.target}'")
