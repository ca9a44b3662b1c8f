"""The torso posture a program is compiled and run in: chosen from its grounded steps.

On the real R1-Lite the torso's joint-target topic is off by default, its vendor moves the
torso through task-space velocity commands, and teams running it keep it still while the
arms work. So the torso takes one of robot.yaml's `torso_postures` before a program's first
step and holds it (docs/robot.md, "Torso postures"): the posture in which the arms reach the
most of the program's steps (their grasp contacts, place points, press points), then the
cheapest (the joint travel of the torso's move there and of the arms over the steps reached,
each joint's travel over its operating speed: seconds at full speed, so the slow torso weighs
three times an arm joint), then the first in robot.yaml's order. Deterministic: every IK
start is seeded. Where a contact run then fails to compile in the chosen posture, both hands
free, the runtime tries the others in this ranking (`maniskill/execute/torso_keeper.py`).

A step is reached in a posture when one arm's IK (`maniskill/compile/ik.py`) reaches every
waypoint of the step's Cartesian plan, instantiated there by the compiler's own instantiator
(so the tool points the way the step asks: down for a top-down grasp, level for a side
grasp), each waypoint seeded from the one before. Cheap checks first: a waypoint farther from
the arm's shoulder than the arm can reach is refused without IK, and the other arm of a run
is tried only when the nearer one misses a step. Nothing else of the compiler runs (no joint
path between waypoints, no timing, no scene check), so a step reached here may still fail to
compile; the choice only ranks postures. Steps are looked at in contact runs, as the compiler
assigns arms (`contact_run`): the arm holding the run's object, else each free arm with the
other one parked; a run's object is carried in the tool once its grasp is reached.
"""

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.contact_run import contact_run
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.compile.waypoint import CartesianPlan
from maniskill.compile.world_state import HeldObject, WorldState
from maniskill.exceptions import CompileError
from maniskill.library import SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

#: The IK of the reach check: few restarts, stopping once within tolerance.
REACH_IK = IKOptions(restarts=2)


@dataclass(frozen=True)
class PostureScore:
    """How a posture serves a program: steps `reached` of `steps`, its `cost` [s] and the
    steps it misses (`missed`: "step 2 (Grasp)")."""

    posture: str
    reached: int
    steps: int
    cost: float
    missed: tuple[str, ...]

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        return {"posture": self.posture, "reached": self.reached, "steps": self.steps,
                "cost_s": round(self.cost, 3), "missed": list(self.missed)}


@dataclass(frozen=True, eq=False)
class PostureChoice:
    """The chosen `posture`, its torso joint values `torso` [rad] and every posture's score
    (robot.yaml's order)."""

    posture: str
    torso: tuple[float, ...]
    scores: tuple[PostureScore, ...]

    @property
    def why(self) -> str:
        """One line: what the chosen posture reaches, against the others."""
        best = next(s for s in self.scores if s.posture == self.posture)
        others = ", ".join(f"{s.posture} {s.reached}" for s in self.scores if s is not best)
        return (f"{self.posture} reaches {best.reached} of {best.steps} steps at cost "
                f"{best.cost:.2f} s (others: {others or 'none'})")

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        return {"posture": self.posture, "torso_rad": [round(v, 4) for v in self.torso],
                "why": self.why, "scores": [s.as_dict() for s in self.scores]}


@dataclass(frozen=True, eq=False)
class _Reached:
    """An arm's look at a run: steps reached (in order, from the first), arm travel [s]
    and the world after them."""

    count: int
    travel: float
    world: WorldState


class TorsoPostureChooser:
    """Chooses one of `postures` (name → torso joints [rad]; default robot.yaml's
    `torso_postures`) for a program (see the module docstring)."""

    def __init__(self, library: SkillLibrary, model: RobotModel,
                 instantiator: TemplateInstantiator, seed: int = 0,
                 postures: Mapping[str, Sequence[float]] | None = None) -> None:
        self.library, self.model, self.instantiator, self.seed = library, model, instantiator, seed
        chosen = model.spec.torso_postures if postures is None else postures
        self.postures = {name: tuple(float(v) for v in values) for name, values in chosen.items()}
        self._ik = {arm: ArmIK(model, arm, REACH_IK) for arm in ARM_SIDES}
        # Seconds per radian (or metre) of each joint at its operating speed.
        self._slowness = np.array([1.0 / model.operating_velocity(j) for j in model.joint_names])

    @functools.cached_property
    def reach(self) -> dict[str, float]:
        """How far [m] each arm's tool-centre point can get from its shoulder (arm_link1's
        origin, which the arm's joints do not move): the sum of the chain's link lengths,
        joint to joint and on to the tool-centre point (an upper bound), plus 1 cm."""
        q = self.model.home
        found = {}
        for arm in ARM_SIDES:
            frames = [f"{arm}_arm_link{k}" for k in range(1, 7)] + [f"{arm}_gripper_link"]
            points = [self.model.frame_pose(q, f).position for f in frames]
            points.append(self.model.tcp_pose(q, arm).position)
            links = np.diff(np.array(points), axis=0)
            found[arm] = float(np.linalg.norm(links, axis=1).sum()) + 0.01
        return found

    def choose(self, steps: Sequence[GroundedStep], world: WorldState) -> PostureChoice:
        """The posture for `steps` from `world` (its torso where the robot is now).

        Raises:
            RobotModelError: the model cannot be evaluated (bad robot files).
        """
        scores = [self.score(name, steps, world) for name in self.postures]
        order = list(self.postures)
        best = min(scores, key=lambda s: (-s.reached, round(s.cost, 6), order.index(s.posture)))
        return PostureChoice(best.posture, self.postures[best.posture], tuple(scores))

    def score(self, posture: str, steps: Sequence[GroundedStep], world: WorldState
              ) -> PostureScore:
        """How many of `steps` the arms reach with the torso at `posture` (from `world`)."""
        q = world.q.copy()
        q[list(self.model.group_indices("torso"))] = self.postures[posture]
        state = replace(world, q=q, posture=posture)
        reached, travel, missed = 0, self._seconds(world.q, state.q), []
        runs = [(self.library.atomic_skill(s.skill).contact, _object(s)) for s in steps]
        i = 0
        while i < len(steps):
            run = [steps[j] for j in contact_run(runs, i)]
            best: _Reached | None = None
            for arm in self._arms(run[0], state):
                look = self._run(run, arm, state)
                if best is None or (look.count, -look.travel) > (best.count, -best.travel):
                    best = look
                if best.count == len(run):
                    break
            count = 0 if best is None else best.count
            reached += count
            missed += [f"step {s.index} ({s.skill})" for s in run[count:]]
            if best is not None:
                travel += best.travel
                if count == len(run):
                    state = best.world
            i += len(run)
        return PostureScore(posture, reached, len(steps), travel, tuple(missed))

    def _arms(self, step: GroundedStep, state: WorldState) -> list[str]:
        """The arms that may do `step`'s run: the holder, else the free ones, nearest first."""
        holder = state.arm_of(_object(step))
        if holder is not None:
            return [holder]
        geometry = step.held or step.target
        arms = state.free_arms()
        if geometry is None:
            return arms
        centre = geometry.centroid
        return sorted(arms, key=lambda a: float(np.linalg.norm(
            self.model.tcp_pose(state.q, a).position - centre)))

    def _run(self, run: list[GroundedStep], arm: str, state: WorldState) -> _Reached:
        other = next(a for a in ARM_SIDES if a != arm)
        if other in state.free_arms():
            state = state.parked(self.model, other)
        count, travel = 0, 0.0
        for step in run:
            done = self._step(step, arm, state)
            if done is None:
                break
            state, moved = done
            count, travel = count + 1, travel + moved
        return _Reached(count, travel, state)

    def _step(self, step: GroundedStep, arm: str, state: WorldState
              ) -> tuple[WorldState, float] | None:
        """The world after `arm` reached every waypoint of `step` and the joint travel
        [rad], or None where it does not (either grasp twin)."""
        step = state.applied_to(self.model, step)
        tcp = self.model.tcp_pose(state.q, arm)
        shoulder = self.model.frame_pose(state.q, f"{arm}_arm_link1").position
        flips: list[int | None] = [None]
        while flips:
            flip = flips.pop(0)
            rng = np.random.default_rng([self.seed, step.index])
            try:
                plan = self.instantiator.instantiate(step, arm, tcp, rng, flip, shoulder,
                                                     opening_m=state.opening(self.model, arm))
            except CompileError:
                return None
            found = self._waypoints(plan, arm, state.q, shoulder)
            if found is not None:
                q, moved = found
                return self._advance(step, arm, plan, state.with_q(q)), moved
            if flip is None and plan.grasp_flip is not None:
                flips.append(plan.grasp_flip ^ 1)
            if not flips and plan.grasp_flip is not None:
                flips.extend(self.instantiator.other_lean(step, flip))
        return None

    def _waypoints(self, plan: CartesianPlan, arm: str, q: Vector, shoulder: Vector
                   ) -> tuple[Vector, float] | None:
        """The configuration at the plan's last waypoint (and the travel), or None."""
        ik, q, travel = self._ik[arm], np.array(q, dtype=float), 0.0
        for number, waypoint in enumerate(plan.waypoints):
            nearest = waypoint.least_pose or waypoint.pose
            if float(np.linalg.norm(nearest.position - shoulder)) > self.reach[arm]:
                return None
            solution = None
            # A line that may end early is reached where it may end, at the latest.
            for pose in (waypoint.pose, waypoint.least_pose):
                if pose is None or solution is not None:
                    continue
                try:
                    solution = ik.solve(pose, waypoint.position_tolerance_m,
                                        np.radians(waypoint.orientation_tolerance_deg), q,
                                        restarts=None if number == 0 else 1, refine=False,
                                        yaw_tolerance=np.radians(waypoint.yaw_tolerance_deg))
                except IKFailed:
                    continue
            if solution is None:
                return None
            travel += self._seconds(q, solution.q)
            q = np.array(solution.q)
        return q, travel

    def _seconds(self, start: Vector, end: Vector) -> float:
        return float((np.abs(np.subtract(end, start)) * self._slowness).sum())

    def _advance(self, step: GroundedStep, arm: str, plan: CartesianPlan,
                 state: WorldState) -> WorldState:
        """What the arm holds after `step` (as the compiler's look-ahead has it)."""
        contact = self.library.atomic_skill(step.skill).contact
        name = _object(step)
        if contact == "establish" and step.held is not None:
            close = next((w for w in plan.waypoints if w.gripper == "close"), None)
            if close is not None:
                return state.after_grasp(step.held.name, HeldObject(arm, close.pose, step.held))
        elif contact == "terminate" and name is not None and name in state.held:
            opened = next((w for w in plan.waypoints if w.gripper == "open"), None)
            tool = opened.pose if opened is not None else self.model.tcp_pose(state.q, arm)
            return state.after_release(name, tool)
        elif step.target is not None and name is not None and name in state.held:
            return state.over_target(name)
        return state


def _object(step: GroundedStep) -> str | None:
    geometry = step.held or step.target
    return geometry.name if geometry else None
