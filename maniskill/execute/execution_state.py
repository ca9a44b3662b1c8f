"""Φ, the execution state: what the runtime knows between steps, and nothing else does.

Per arm: what it holds (a scene id), the contact width its grasp was grounded at, the
measured gripper opening and finger effort; per object: its last grounded geometry and,
once let go, where the tool let it go. The runtime is the only writer: each `with_*`
returns a new state. The compiler gets a read-only copy (`world`): the measured
configuration, what each arm holds and where its tool was when that object was last
grounded; it looks ahead by making new states from that copy.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.read_only_array import read_only_array, read_only_mapping
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class ArmState:
    """One arm: the object it `holds` (scene id, None: nothing), the object it `touches`
    (held or pressed, by the stages' declared effects; None: nothing), the `contact_width`
    [m] its grasp was grounded at, the `grip_width` [m] where the compiler expected the pads
    to stop (the held cloud's span between them; None: not known), the measured gripper
    `opening` [m] and finger `effort` [N] (the mean magnitude of the two fingers' forces)."""

    holds: str | None = None
    contact_width: float | None = None
    grip_width: float | None = None
    opening: float = 0.0
    effort: float = 0.0
    touches: str | None = None


@dataclass(frozen=True, eq=False)
class ExecutionState:
    """Φ (see the module docstring). `q` is the measured configuration [rad or m] in the
    robot model's joint order; `run_arm` maps a step index to the arm chosen for its run
    of contact (it stays once chosen); `posture` the torso posture the runtime holds
    (robot.yaml's `torso_postures`; None: not chosen yet)."""

    q: Vector
    arms: Mapping[str, ArmState]
    objects: Mapping[str, ObjectGeometry] = field(default_factory=dict)
    grounded_at: Mapping[str, Vector] = field(default_factory=dict)  # q when last grounded
    released: Mapping[str, Vector] = field(default_factory=dict)
    run_arm: Mapping[int, str] = field(default_factory=dict)
    posture: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only_array(self.q))
        for name in ("arms", "objects", "grounded_at", "released", "run_arm"):
            object.__setattr__(self, name, read_only_mapping(getattr(self, name)))

    @classmethod
    def initial(cls, q: Vector, openings: Mapping[str, float]) -> "ExecutionState":
        """Φ at the start: nothing held, the measured joints and gripper openings."""
        return cls(q, {arm: ArmState(opening=openings[arm]) for arm in ARM_SIDES})

    def holder(self, ident: str | None) -> str | None:
        """The arm holding object `ident`, or None."""
        return next((a for a, s in self.arms.items() if ident and s.holds == ident), None)

    def free_arms(self) -> tuple[str, ...]:
        """The arms that hold and touch nothing (an arm pinning an object is busy)."""
        return tuple(a for a in ARM_SIDES
                     if self.arms[a].holds is None and self.arms[a].touches is None)

    def with_measured(self, q: Vector, openings: Mapping[str, float],
                      efforts: Mapping[str, float]) -> "ExecutionState":
        """The state with the joints, openings and efforts measured now."""
        arms = {a: replace(s, opening=openings[a], effort=efforts[a])
                for a, s in self.arms.items()}
        return replace(self, q=q, arms=arms)

    def with_grounded(self, geometry: Mapping[str, ObjectGeometry]) -> "ExecutionState":
        """The state with these objects' latest geometry, grounded at the joints `q`."""
        seen = {name: self.q for name in geometry}
        return replace(self, objects={**self.objects, **geometry},
                       grounded_at={**self.grounded_at, **seen})

    def with_grasp(self, arm: str, ident: str, contact_width: float,
                   grip_width: float | None = None) -> "ExecutionState":
        """The state after `arm` closed on `ident`, grounded `contact_width` [m] across, the
        pads expected to stop at `grip_width` [m]."""
        arms = dict(self.arms)
        arms[arm] = replace(arms[arm], holds=ident, touches=ident, contact_width=contact_width,
                            grip_width=grip_width)
        released = {k: v for k, v in self.released.items() if k != ident}
        return replace(self, arms=arms, released=released)

    def with_release(self, arm: str, tool_position: Vector) -> "ExecutionState":
        """The state after `arm` opened, its tool at `tool_position` [m]."""
        arms = dict(self.arms)
        ident = arms[arm].holds
        arms[arm] = replace(arms[arm], holds=None, touches=None, contact_width=None,
                            grip_width=None)
        released = dict(self.released)
        if ident is not None:
            released[ident] = np.array(tool_position, dtype=float)
        return replace(self, arms=arms, released=released)

    def with_touch(self, arm: str, ident: str | None) -> "ExecutionState":
        """The state with `arm` in contact with `ident` (None: with nothing)."""
        arms = dict(self.arms)
        arms[arm] = replace(arms[arm], touches=ident)
        return replace(self, arms=arms)

    def with_posture(self, posture: str) -> "ExecutionState":
        """The state with the torso held at `posture` from now on."""
        return replace(self, posture=posture)

    def with_run_arm(self, steps: range, arm: str) -> "ExecutionState":
        """The state with `arm` chosen for every step index in `steps`."""
        return replace(self, run_arm={**self.run_arm, **{i: arm for i in steps}})

    def world(self, model: RobotModel) -> WorldState:
        """The compiler's read-only copy: the measured joints, each held object with its
        last grounded geometry, carried by the tool from where it was then, and the torso
        posture held."""
        held = {}
        for arm, ident in ((a, s.holds) for a, s in self.arms.items() if s.holds):
            geometry = self.objects.get(ident)
            if geometry is None:  # never grounded: a point at the tool
                tool = model.tcp_pose(self.q, arm)
                held[ident] = HeldObject(arm, tool, ObjectGeometry(ident, tool.position[None, :],
                                                                  {}))
                continue
            held[ident] = HeldObject(arm, model.tcp_pose(self.grounded_at[ident], arm), geometry)
        pinning = {a: s.touches for a, s in self.arms.items()
                   if s.touches is not None and s.holds is None}
        return WorldState(self.q, held, pinning=pinning, posture=self.posture)

    def as_dict(self) -> dict[str, object]:
        """The state as plain data for the trace (geometry as dimensions only)."""
        return {
            "posture": self.posture,
            "arms": {a: {"holds": s.holds, "touches": s.touches,
                         "contact_width_m": s.contact_width, "grip_width_m": s.grip_width,
                         "opening_m": round(s.opening, 5), "effort_n": round(s.effort, 3)}
                     for a, s in self.arms.items()},
            "released": {k: [round(float(v), 4) for v in p] for k, p in self.released.items()},
        }
