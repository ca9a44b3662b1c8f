"""The world as the compiler sees it: a read-only copy of the execution state Φ.

The runtime owns Φ (`maniskill/execute/execution_state.py`) and hands the compiler a
`WorldState` made from it: the measured configuration, what each arm holds and where the
tool had it when it was grounded. The compiler never changes it; to look ahead over a run
of steps it makes new states from it (`after_grasp`, `after_release`, ...), so a candidate
arm that fails leaves nothing behind.
"""

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.read_only_array import read_only_array, read_only_mapping
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]


def _moved(geometry: ObjectGeometry, motion: Pose) -> ObjectGeometry:
    return ObjectGeometry(geometry.name, motion.apply(geometry.points), geometry.dimensions)


def _moved_keypoint(keypoint: GroundedKeypoint, motion: Pose) -> GroundedKeypoint:
    normal = None if keypoint.normal is None else motion.rotation @ keypoint.normal
    return GroundedKeypoint(keypoint.label, motion.apply(keypoint.position), normal)


@dataclass(frozen=True, eq=False)
class HeldObject:
    """An object in a gripper: the `arm`, the tool's pose when the object was grounded
    (`grasped_at`, base_link) and its `geometry` as grounded then; `over_target` once it
    has been carried to a target (let go there, it is in or on it)."""

    arm: str
    grasped_at: Pose
    geometry: ObjectGeometry
    over_target: bool = False

    def carried(self, tool: Pose) -> Pose:
        """The rigid motion from where the object was grounded to where `tool` has it."""
        motion = tool.matrix @ np.linalg.inv(self.grasped_at.matrix)
        return Pose.from_matrix("base_link", "base_link", motion)


@dataclass(frozen=True, eq=False)
class WorldState:
    """The configuration `q` [rad or m, the model's joint order], the objects `held`
    (name → holding), the objects let go of (`placed`: name → their rigid motion since
    grounding, None when let go in or on a target: part of it from then on, no obstacle of
    their own), the arms `pinning` an object they do not hold (arm → object: busy, and
    standing still where they are) and the torso `posture` the program holds (robot.yaml's
    `torso_postures`; None: not chosen yet, the compiler chooses it before the first step)."""

    q: Vector
    held: Mapping[str, HeldObject] = field(default_factory=dict)
    placed: Mapping[str, Pose | None] = field(default_factory=dict)
    pinning: Mapping[str, str] = field(default_factory=dict)
    posture: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only_array(self.q))
        for name in ("held", "placed", "pinning"):
            object.__setattr__(self, name, read_only_mapping(getattr(self, name)))

    @classmethod
    def at_start(
        cls,
        model: RobotModel,
        q: Vector | None = None,
        holding: Mapping[str, str] | None = None,
        steps: Sequence[GroundedStep] = (),
    ) -> "WorldState":
        """The world at configuration `q` (default: home) with `holding` naming the arm of
        each object already in a gripper: its geometry as `steps` ground it (held by one
        of them, or an obstacle to them), taken as carried by that arm's tool from here."""
        q = model.configuration(q)
        seen = [g for s in steps for g in (s.held, s.target, *s.obstacles) if g is not None]
        held: dict[str, HeldObject] = {}
        for name, arm in (holding or {}).items():
            tool = model.tcp_pose(q, arm)
            geometry = next((g for g in seen if g.name == name), None) or ObjectGeometry(
                name, tool.position[None, :], {}
            )
            held[name] = HeldObject(arm, tool, geometry)
        return cls(q, held)

    def arm_of(self, name: str | None) -> str | None:
        """The arm holding object `name`, or None."""
        held = self.held.get(name) if name else None
        return held.arm if held else None

    def free_arms(self) -> list[str]:
        """The arms that hold nothing and pin nothing."""
        busy = {h.arm for h in self.held.values()} | set(self.pinning)
        return [a for a in ARM_SIDES if a not in busy]

    def with_q(self, q: Vector) -> "WorldState":
        """The same world at configuration `q` (what the arms hold moves along)."""
        return replace(self, q=q)

    def with_posture(self, model: RobotModel, posture: str) -> "WorldState":
        """The world with the torso at robot.yaml's posture `posture`, held from now on (the
        arms' joints as they are; what they hold moves along).

        Raises:
            KeyError: no such posture.
        """
        q = self.q.copy()
        q[list(model.group_indices("torso"))] = model.spec.torso_postures[posture]
        return replace(self, q=q, posture=posture)

    def opening(self, model: RobotModel, arm: str) -> float:
        """How far `arm`'s fingers are open in `q` [m]."""
        gripper = model.spec.gripper(arm)
        first, second = (float(self.q[model.index(j)]) for j in gripper.fingers)
        return gripper.opening(first, second)

    def parked(self, model: RobotModel, arm: str) -> "WorldState":
        """The world with `arm` at its park configuration."""
        q = self.q.copy()
        q[list(model.group_indices(f"{arm}_arm"))] = model.park_position(arm)
        return self.with_q(q)

    def after_grasp(self, name: str, held: HeldObject) -> "WorldState":
        """The world after a gripper closed on object `name`."""
        placed = {k: v for k, v in self.placed.items() if k != name}
        return replace(self, held={**self.held, name: held}, placed=placed)

    def over_target(self, name: str) -> "WorldState":
        """The world once held object `name` has been carried to its target."""
        return replace(self, held={**self.held, name: replace(self.held[name], over_target=True)})

    def after_release(self, name: str, tool: Pose) -> "WorldState":
        """The world after the gripper holding `name` opened with its tool at `tool`."""
        held = self.held[name]
        rest = {k: v for k, v in self.held.items() if k != name}
        motion = None if held.over_target else held.carried(tool)
        return replace(self, held=rest, placed={**self.placed, name: motion})

    def motion(self, model: RobotModel, name: str) -> Pose | None:
        """How object `name` has moved since it was grounded (None: not at all, or let go
        in or on a target)."""
        if name in self.held:
            held = self.held[name]
            return held.carried(model.tcp_pose(self.q, held.arm))
        return self.placed.get(name)

    def applied_to(self, model: RobotModel, step: GroundedStep) -> GroundedStep:
        """`step` as this world has left the scene: the objects an arm holds where its tool
        has them (the step's held object, its keypoints, and another arm's object among the
        obstacles), objects let go where they were let go, and objects let go in or on a
        target no obstacles of their own."""
        roles = step.artifact["spec"]["contract"]["keypoints"]
        changes: dict[str, object] = {}
        for role in ("held", "target"):
            geometry = step.held if role == "held" else step.target
            motion = self.motion(model, geometry.name) if geometry is not None else None
            if geometry is None or motion is None:
                continue
            changes[role] = _moved(geometry, motion)
            keypoints = changes.get("keypoints", step.keypoints)
            assert isinstance(keypoints, tuple)
            changes["keypoints"] = tuple(
                _moved_keypoint(k, motion) if roles.get(k.label, {}).get("role") == role else k
                for k in keypoints
            )
        obstacles = []
        for obstacle in step.obstacles:
            if obstacle.name in self.placed and self.placed[obstacle.name] is None:
                continue  # in or on its target
            motion = self.motion(model, obstacle.name)
            obstacles.append(obstacle if motion is None else _moved(obstacle, motion))
        changes["obstacles"] = tuple(obstacles)
        return replace(step, **changes)  # type: ignore[arg-type]
