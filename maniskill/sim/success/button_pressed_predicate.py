"""Pressing success: a push button pushed down past its fixture's pressed depth."""

from dataclasses import dataclass
from typing import TYPE_CHECKING

from maniskill.sim.objects.fixture_mjcf import joint_name
from maniskill.sim.objects.fixture_spec import PushButtonSpec
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.success_errors import PredicateWorldError
from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import instance, joint_value

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene


@dataclass(frozen=True)
class ButtonPressed:
    """The button of push-button fixture `object` is pressed.

    Measures how far [m] its cap is pushed down from the top stop; passes at ≥ the fixture's
    `pressed_depth` (library data). Evaluate it while the press holds: the spring returns it.
    """

    object: str

    @property
    def name(self) -> str:
        """Its registry name."""
        return "button_pressed"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: no such object, or it is not a push button."""
        spec = load_object_library().get(instance(world, self.name, self.object).object)
        button = spec.fixture
        if not isinstance(button, PushButtonSpec):
            raise PredicateWorldError(self.name, f"push button '{self.object}'", (
                i.id for i in world.instances
                if isinstance(load_object_library().get(i.object).fixture, PushButtonSpec)))
        depth = joint_value(world, self.name, joint_name(self.object, spec))
        return SuccessResult(self.name, compare(depth, ">=", button.pressed_depth), depth,
                             button.pressed_depth, "m", ">=",
                             f"the {button.part} of '{self.object}' pushed {depth * 1000:.2f} "
                             f"mm down (travel {button.travel * 1000:.1f} mm)")
