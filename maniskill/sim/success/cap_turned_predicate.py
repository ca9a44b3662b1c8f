"""Unscrewing success: a screw cap turned past its fixture's unscrew angle."""

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from maniskill.sim.objects.fixture_mjcf import joint_name
from maniskill.sim.objects.fixture_spec import ScrewCapSpec
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.success_errors import PredicateWorldError
from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import instance, joint_value

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene


@dataclass(frozen=True)
class CapTurned:
    """The cap of screw-cap fixture `object` is unscrewed.

    Measures the cap's hinge angle [deg] (counter-clockwise seen from above, the loosening
    sense); passes at ≥ the fixture's `unscrew_angle` (library data, at most 120 deg).
    """

    object: str

    @property
    def name(self) -> str:
        """Its registry name."""
        return "cap_turned"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: no such object, or it has no screw cap."""
        spec = load_object_library().get(instance(world, self.name, self.object).object)
        cap = spec.fixture
        if not isinstance(cap, ScrewCapSpec):
            raise PredicateWorldError(self.name, f"screw cap on '{self.object}'", (
                i.id for i in world.instances
                if isinstance(load_object_library().get(i.object).fixture, ScrewCapSpec)))
        angle = math.degrees(joint_value(world, self.name, joint_name(self.object, spec)))
        threshold = math.degrees(cap.unscrew_angle)
        return SuccessResult(self.name, compare(angle, ">=", threshold), angle, threshold,
                             "deg", ">=", f"the {cap.part} of '{self.object}' turned "
                             f"{angle:.1f} deg counter-clockwise from closed")
