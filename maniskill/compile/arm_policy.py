"""Which arm runs a run of contact steps: candidates tried in order, the cheapest kept.

A candidate is an arm, whether the other arm parks first, and the grasp twin of the run's
first step. Per arm (the one whose tool is nearest the object first), the policy tries the
other arm where it is with the least-turn grasp, then the grasp's twin if that failed (a
later wrist turn out of range, the wrist camera of a side grasp on the table), unless the
twin cannot help (`StepPlanner.twins_after`). If a try failed on the other arm (free or
holding): a self-collision with it, or the scene check finding the moving hand or what it
carries at one of its links, that arm is in the way: the candidates with it parked at
robot.yaml's `park` configuration come next, the move there added to their cost, reusing
the plans still clear with it out of the way. An arm that pins something (a Press in mode
pin) is busy and never parked. An arm's first candidate that plans every step ends its
tries; so does one whose cost so far reaches the best arm's (costs only add up: it cannot
win), an outcome of its own, `PRUNED`. The cheapest arm wins, the first on a tie.

The policy keeps no world of its own: it plans from the `WorldState` (Φ) it is given.
"""

from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.joint_path import JointPath
from maniskill.compile.step_planner import TASK_FAILURES, PlannedStep, StepFailed, StepPlanner
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.compile.waypoint import CartesianPlan
from maniskill.compile.world_state import WorldState
from maniskill.exceptions import CompileError
from maniskill.robot.facts import ARM_SIDES


@dataclass(frozen=True)
class Candidate:
    """One way to run a contact run: on `arm`, the other arm parked first or left where it
    is, with grasp twin `flip` for the run's first step (None: the least wrist turn)."""

    arm: str
    other_parked: bool
    flip: int | None

    @property
    def other(self) -> str:
        """The arm that does not run it."""
        return next(a for a in ARM_SIDES if a != self.arm)


@dataclass(frozen=True)
class FailedTry:
    """One failed try of an arm: where (`where`) and why (an error, put into words only when
    shown: a collision's time is worked out then)."""

    where: str
    why: CompileError | str


def _said(tries: list[FailedTry]) -> str:
    return "; then ".join(f"{t.where}{t.why}" for t in tries)


def _why_not(outcomes: "list[Outcome]") -> list[FailedTry]:
    """Why an arm whose tries ended in `outcomes` was not chosen: each failure in turn, or,
    stopped as costlier, that alone (its earlier failures are not why it lost)."""
    if outcomes[-1].status is OutcomeStatus.PRUNED:
        outcomes = outcomes[-1:]
    return [o.failure for o in outcomes if o.failure is not None]


class OutcomeStatus(Enum):
    """How trying a candidate ended."""

    PLANNED = "planned"  # every step of the run planned
    FAILED = "failed"  # a step failed with one of `TASK_FAILURES`
    PRUNED = "pruned"  # stopped: its cost so far already reaches the best arm's


@dataclass(frozen=True, eq=False)
class Outcome:
    """What trying one candidate gave: its cost (planned: the run's; pruned: so far [rad]),
    or why it failed; the plans it made, by place in the run; and, for a least-turn try,
    the twin of the grasp it chose (the one to try should it fail)."""

    candidate: Candidate
    status: OutcomeStatus
    cost: float | None = None
    failure: FailedTry | None = None
    error: CompileError | None = None  # the failure of a failed try, as raised
    planned: tuple[PlannedStep, ...] = ()
    twin: int | None = None

    @classmethod
    def failed(
        cls,
        candidate: Candidate,
        step: GroundedStep,
        error: CompileError,
        planned: tuple[PlannedStep, ...],
        twin: int | None,
    ) -> "Outcome":
        where = f"step {step.index} ({step.skill}): "
        if candidate.other_parked:
            where = f"with the {candidate.other} arm parked, {where}"
        failure = FailedTry(where, error)
        return cls(candidate, OutcomeStatus.FAILED, None, failure, error, planned, twin)

    @classmethod
    def pruned(cls, candidate: Candidate, step: GroundedStep, cost: float, best: float
               ) -> "Outcome":
        failure = FailedTry(
            "", f"costs at least {cost:.2f} after step {step.index}, more than {best:.2f}"
        )
        return cls(candidate, OutcomeStatus.PRUNED, cost, failure)

    def blocked_by(self, arm: str) -> bool:
        """Whether it failed on a link of `arm` (that arm in the way): an IK self-collision,
        or the scene check finding the moving arm, or what it carries, at one of its links."""
        if isinstance(self.error, CollisionRisk):
            return any(name.startswith(f"{arm}_")
                       for name in (self.error.link, self.error.obstacle))
        return isinstance(self.error, IKFailed) and any(
            link.startswith(f"{arm}_") for pair in self.error.collisions for link in pair
        )


@dataclass(frozen=True, eq=False)
class ArmChoice:
    """The arm (and grasp twin, None for the least wrist turn) chosen for a run of steps,
    with each candidate's cost (None: unreachable) and why the others could not do it."""

    arm: str
    flip: int | None
    costs: dict[str, float | None]
    tries: dict[str, list[FailedTry]]
    plans: dict[int, tuple[CartesianPlan, JointPath]] = field(default_factory=dict)
    park_other: bool = False  # the plans need the other arm parked first

    @property
    def reasons(self) -> dict[str, str]:
        """Why each arm that was not chosen could not do it, one line per arm."""
        return {arm: _said(tries) for arm, tries in self.tries.items() if tries}


class ArmPolicy:
    """Tries the candidates of a contact run with a step planner and picks the cheapest."""

    def __init__(self, planner: StepPlanner) -> None:
        self.planner = planner

    def choose(self, run: list[GroundedStep], state: WorldState, arms: list[str]) -> ArmChoice:
        """The candidate of `arms` that does every step of `run` from `state` at the lowest
        cost.

        Raises:
            StepFailed: no candidate does them all (each arm's reason is given).
            CompileError: a step's template or grounding cannot be used (bad input, as
                raised: not a reason to try another arm).
        """
        costs: dict[str, float | None] = {}
        tries: dict[str, list[FailedTry]] = {}
        won: dict[str, Outcome] = {}
        reachable: dict[str, float] = {}
        for arm in self.planner.nearest_first(run[0], state, arms):
            best = min(reachable.values(), default=None)
            outcomes = self.arm_outcomes(run, state, arm, best)
            last = outcomes[-1]
            costs[arm] = last.cost
            if last.status is OutcomeStatus.PLANNED and last.cost is not None:
                won[arm], reachable[arm] = last, last.cost
            else:
                tries[arm] = _why_not(outcomes)
        if not won:
            raise self._nobody(run[0], tries)
        arm = min(reachable, key=lambda a: reachable[a])  # the first on a tie
        chosen = won[arm]
        plans = {step.index: planned for step, planned in zip(run, chosen.planned, strict=True)}
        return ArmChoice(arm, chosen.candidate.flip, costs, tries, plans,
                         chosen.candidate.other_parked)

    def _nobody(self, first: GroundedStep, tries: dict[str, list[FailedTry]]) -> StepFailed:
        said = "; ".join(f"{a}: {_said(tries[a])}" for a in ARM_SIDES if tries.get(a))
        return StepFailed(
            first.index,
            first.skill,
            f"no free arm can do it on {self.planner.object_of(first)} and the steps that keep "
            f"that object; {said or 'no arm is free'}",
        )

    def arm_outcomes(
        self, run: list[GroundedStep], state: WorldState, arm: str, best: float | None
    ) -> list[Outcome]:
        """The outcomes of `arm`'s candidates, in the order tried, up to the first that is
        not a failure (`best`: the cost to beat, None: none yet)."""
        other = next(a for a in ARM_SIDES if a != arm)
        parked = state.parked(self.planner.model, other)
        # The other arm stays where it is unless it is in the way; then it parks, if it is
        # not parked already. An arm that pins something stands where it is: never parked.
        may_park = not np.allclose(parked.q, state.q) and other not in state.pinning
        # Plans made with the other arm where it was, by (twin, place in the run): the
        # parked world reuses those still clear with the other arm out of the way.
        made: dict[tuple[int | None, int], PlannedStep] = {}
        outcomes: list[Outcome] = []
        for other_parked in (False, True):
            if other_parked and not (may_park and any(o.blocked_by(other) for o in outcomes)):
                break
            world = parked if other_parked else state
            extra = self.planner.travel(state, parked, other) if other_parked else 0.0
            flips: list[int | None] = [None]  # the least-turn grasp first
            while flips:
                candidate = Candidate(arm, other_parked, flips.pop(0))
                outcome = self.outcome(candidate, run, world, extra, made, best)
                outcomes.append(outcome)
                error = outcome.error
                if error is None:  # planned or pruned: this arm's tries are over
                    return outcomes
                if not other_parked:
                    made.update(((candidate.flip, n), p) for n, p in enumerate(outcome.planned))
                    if may_park and outcome.blocked_by(other):
                        break  # the other arm is in the way: park it, not a twin
                pending: list[int | None] = flips if outcome.twin is None else [outcome.twin]
                flips = self.planner.twins_after(error, run, arm, world, candidate.flip, pending)
        return outcomes

    def _entered_for(self, run: list[GroundedStep], number: int, arm: str,
                     before: list[WorldState], now: WorldState, flip: int | None
                     ) -> tuple[PlannedStep, WorldState, PlannedStep] | None:
        """Step `number` of `run` planned after the step before is planned again, its last
        free move entered in a branch from which this step's first lines can be followed
        (`plan_joint_path`'s lookahead): the step before, the world after it and this step;
        None where there is no step before, no line to look ahead to, or that fails too.
        `before`: the world each step so far started from; `now`: the world after them.
        A pour's tilt, for one, can run into a wrist limit from the branch the carry over
        the target happened to choose."""
        if number == 0:
            return None
        previous, start = run[number - 1], before[number - 1]
        lines = self.planner.leading_lines(run[number], arm, now)
        if not lines:
            return None
        try:
            again = self.planner.plan(previous, arm, start, flip if number == 1 else None,
                                      lookahead=lines)
            after = self.planner.advance(previous, arm, again[0], again[1], start)
            return again, after, self.planner.plan(run[number], arm, after, None)
        except TASK_FAILURES:
            return None

    def outcome(
        self,
        candidate: Candidate,
        run: list[GroundedStep],
        world: WorldState,
        extra: float,
        made: dict[tuple[int | None, int], PlannedStep],
        best: float | None,
    ) -> Outcome:
        """`candidate` tried on `run` from `world` (`extra`: the cost of getting there [rad];
        `made`: plans a parked candidate may reuse), pruned once its cost reaches `best`."""
        arm, flip = candidate.arm, candidate.flip
        trial = world
        planned: list[PlannedStep] = []
        before: list[WorldState] = []  # the world each planned step started from
        twin: int | None = None
        cost = extra
        for number, step in enumerate(run):
            try:
                done = None
                if candidate.other_parked:
                    done = self.planner.reusable(made.get((flip, number)), step, arm, trial)
                if done is None:
                    try:
                        done = self.planner.plan(step, arm, trial, flip if number == 0 else None)
                    except IKFailed as failure:
                        entered = self._entered_for(run, number, arm, before, trial, flip)
                        if entered is None:
                            raise failure from None
                        planned[-1], trial, done = entered
                plan, path = done
                planned.append(done)
                before.append(trial)
                if number == 0 and flip is None and plan.grasp_flip is not None:
                    twin = plan.grasp_flip ^ 1  # the twin, should this fail
                trial = self.planner.advance(step, arm, plan, path, trial)
            except TASK_FAILURES as error:
                return Outcome.failed(candidate, step, error, tuple(planned), twin)
            # Costs only add up: once past the best arm's, this one cannot win.
            cost = self.planner.cost([p for _, p in planned]) + extra
            if best is not None and cost >= best and number < len(run) - 1:
                return Outcome.pruned(candidate, step, cost, best)
        return Outcome(candidate, OutcomeStatus.PLANNED, cost, planned=tuple(planned))
