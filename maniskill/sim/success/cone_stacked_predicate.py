"""Stacking success: one cone nested on another, their axes within 1.5 cm."""

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.success_result import SuccessResult, compare
from maniskill.sim.success.world_state import body_frame, instance

if TYPE_CHECKING:
    from maniskill.sim.scene_builder import BuiltScene

#: The upper cone's origin may be at most this far [m] from the lower cone's axis.
STACK_OFFSET = 0.015


@dataclass(frozen=True)
class ConeStacked:
    """Cone `object` is stacked on cone `target`.

    Measures the distance [m] of `object`'s origin (the middle of its base) from `target`'s
    axis; passes at ≤ 0.015 m when, besides, that origin lies along the axis above `target`'s
    base and below its tip (it rests on it, not beside it).
    """

    object: str
    target: str

    @property
    def name(self) -> str:
        """Its registry name."""
        return "cone_stacked"

    def evaluate(self, world: "BuiltScene") -> SuccessResult:
        """Raises: PredicateWorldError: either object is missing."""
        instance(world, self.name, self.object)
        lower = load_object_library().get(instance(world, self.name, self.target).object)
        upper_origin, _ = body_frame(world, self.object)
        lower_origin, rotation = body_frame(world, self.target)
        axis = rotation[:, 2]
        offset = upper_origin - lower_origin
        along = float(offset @ axis)
        distance = float(np.linalg.norm(offset - along * axis))
        on_top = 0.0 < along < lower.height
        return SuccessResult(self.name, on_top and compare(distance, "<=", STACK_OFFSET),
                             distance, STACK_OFFSET, "m", "<=",
                             f"'{self.object}' {distance * 100:.2f} cm off the axis of "
                             f"'{self.target}', {along * 100:.2f} cm up it (on top: "
                             f"0..{lower.height * 100:.1f} cm)")
