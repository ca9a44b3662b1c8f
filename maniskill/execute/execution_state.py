"""Φ, the execution state: what the runtime knows between steps, and nothing else does.

Per arm: what it holds (a scene id), the contact width its grasp was grounded at, the
measured gripper opening and finger effort; per object: its last grounded geometry and,
once let go, where the tool let it go. The runtime is the only writer: each `with_*`
returns a new state. The compiler gets the measured configuration and what each arm holds
from it, and simulates forward on its own copy to look ahead.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import ObjectGeometry

Vector = NDArray[np.float64]

ARMS = ("left", "right")


@dataclass(frozen=True)
class ArmState:
    """One arm: the object it `holds` (scene id, None: nothing), the `contact_width` [m]
    its grasp was grounded at, the measured gripper `opening` [m] and finger `effort` [N]
    (the mean magnitude of the two fingers' forces)."""

    holds: str | None = None
    contact_width: float | None = None
    opening: float = 0.0
    effort: float = 0.0


def _frozen_map(values: Mapping[str, object]) -> Mapping[str, object]:
    return MappingProxyType(dict(values))


@dataclass(frozen=True, eq=False)
class ExecutionState:
    """Φ (see the module docstring). `q` is the measured configuration [rad or m] in the
    robot model's joint order; `run_arm` maps a step index to the arm chosen for its run
    of contact (it stays once chosen)."""

    q: Vector
    arms: Mapping[str, ArmState]
    objects: Mapping[str, ObjectGeometry] = field(default_factory=dict)
    released: Mapping[str, Vector] = field(default_factory=dict)
    run_arm: Mapping[int, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        q = np.array(self.q, dtype=float)
        q.setflags(write=False)
        object.__setattr__(self, "q", q)
        for name in ("arms", "objects", "released", "run_arm"):
            object.__setattr__(self, name, _frozen_map(getattr(self, name)))

    @classmethod
    def initial(cls, q: Vector, openings: Mapping[str, float]) -> "ExecutionState":
        """Φ at the start: nothing held, the measured joints and gripper openings."""
        return cls(q, {arm: ArmState(opening=openings[arm]) for arm in ARMS})

    def holder(self, ident: str | None) -> str | None:
        """The arm holding object `ident`, or None."""
        return next((a for a, s in self.arms.items() if ident and s.holds == ident), None)

    def free_arms(self) -> tuple[str, ...]:
        """The arms that hold nothing."""
        return tuple(a for a in ARMS if self.arms[a].holds is None)

    def holding(self) -> dict[str, str]:
        """Object scene id → the arm holding it."""
        return {s.holds: a for a, s in self.arms.items() if s.holds is not None}

    def with_measured(self, q: Vector, openings: Mapping[str, float],
                      efforts: Mapping[str, float]) -> "ExecutionState":
        """The state with the joints, openings and efforts measured now."""
        arms = {a: replace(s, opening=openings[a], effort=efforts[a])
                for a, s in self.arms.items()}
        return replace(self, q=q, arms=arms)

    def with_grounded(self, geometry: Mapping[str, ObjectGeometry]) -> "ExecutionState":
        """The state with these objects' latest grounded geometry."""
        return replace(self, objects={**self.objects, **geometry})

    def with_grasp(self, arm: str, ident: str, contact_width: float) -> "ExecutionState":
        """The state after `arm` closed on `ident`, grounded `contact_width` [m] across."""
        arms = dict(self.arms)
        arms[arm] = replace(arms[arm], holds=ident, contact_width=contact_width)
        released = {k: v for k, v in self.released.items() if k != ident}
        return replace(self, arms=arms, released=released)

    def with_release(self, arm: str, tool_position: Vector) -> "ExecutionState":
        """The state after `arm` opened, its tool at `tool_position` [m]."""
        arms = dict(self.arms)
        ident = arms[arm].holds
        arms[arm] = replace(arms[arm], holds=None, contact_width=None)
        released = dict(self.released)
        if ident is not None:
            released[ident] = np.array(tool_position, dtype=float)
        return replace(self, arms=arms, released=released)

    def with_run_arm(self, steps: range, arm: str) -> "ExecutionState":
        """The state with `arm` chosen for every step index in `steps`."""
        return replace(self, run_arm={**self.run_arm, **{i: arm for i in steps}})

    def as_dict(self) -> dict[str, object]:
        """The state as plain data for the trace (geometry as dimensions only)."""
        return {
            "arms": {a: {"holds": s.holds, "contact_width_m": s.contact_width,
                         "opening_m": round(s.opening, 5), "effort_n": round(s.effort, 3)}
                     for a, s in self.arms.items()},
            "released": {k: [round(float(v), 4) for v in p] for k, p in self.released.items()},
        }
