"""The arm policy: candidates in order, the costlier pruned without an exception, the cheapest
chosen; on a scripted step planner (exact costs and failures) and on the real one."""

from dataclasses import dataclass

import numpy as np
import pytest

from maniskill.compile.arm_policy import ArmPolicy, Candidate, Outcome, OutcomeStatus
from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import ProgramCompiler, StepFailed
from maniskill.compile.step_planner import StepPlanner
from maniskill.compile.trajectory_errors import IKFailed, IKStatus
from maniskill.compile.world_state import WorldState
from maniskill.exceptions import CompileError
from maniskill.fill.filler import request_for_step
from maniskill.library import SkillLibrary
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder, grounded
from tests.compile.test_program_compiler import grasp_step, lift_step, top_grasp

# A try of one step: (arm, other arm parked, twin asked for, step index).
Call = tuple[str, bool, int | None, int]


@dataclass(frozen=True)
class _Plan:
    grasp_flip: int | None


@dataclass(frozen=True)
class _Path:
    cost: float


class ScriptedPlanner(StepPlanner):
    """A step planner whose steps cost or fail as `script` says, by `Call` (a twin is asked
    for the first step only); it records the calls in order. A step the script does not name
    costs 1.0; the first step's least-turn plan takes twin 0."""

    def __init__(self, model: RobotModel, script: dict[Call, float | CompileError]) -> None:
        self.model, self.script = model, script
        self.calls: list[Call] = []

    def _parked(self, state: WorldState, arm: str) -> bool:
        other = "right" if arm == "left" else "left"
        indices = list(self.model.group_indices(f"{other}_arm"))
        return bool(np.allclose(state.q[indices], self.model.park_position(other)))

    def plan(  # type: ignore[override]
        self, step: GroundedStep, arm: str, state: WorldState, flip: int | None = None
    ) -> tuple[_Plan, _Path]:
        call = (arm, self._parked(state, arm), flip, step.index)
        self.calls.append(call)
        what = self.script.get(call, 1.0)
        if isinstance(what, CompileError):
            raise what
        return _Plan(0 if flip is None else flip), _Path(what)

    def advance(self, step, arm, plan, path, state):  # type: ignore[no-untyped-def]
        return state

    def leading_lines(self, step, arm, state):  # type: ignore[no-untyped-def]
        return ()  # no step here starts with lines to look ahead to

    def cost(self, paths):  # type: ignore[no-untyped-def]
        return float(sum(p.cost for p in paths))

    def reusable(self, made, step, arm, state):  # type: ignore[no-untyped-def]
        return None

    def twins_after(self, error, run, arm, world, flip, pending):  # type: ignore[no-untyped-def]
        # As the real one: a grasp that failed before it chose a twin tries the other.
        return pending or ([1] if flip is None else [])

    def nearest_first(self, step, state, arms):  # type: ignore[no-untyped-def]
        return list(arms)

    def object_of(self, step):  # type: ignore[no-untyped-def]
        return "lego"

    def travel(self, before, after, arm):  # type: ignore[no-untyped-def]
        return 0.25


def _run(library: SkillLibrary, length: int) -> list[GroundedStep]:
    lego = cylinder("lego", 0.42, 0.0, 0.02, 0.04)
    return [grasp_step(library, lego, 0)] + [lift_step(library, lego, i) for i in range(1, length)]


def _unreachable(model: RobotModel) -> IKFailed:
    return IKFailed(model.tcp_pose(model.configuration(None), "left"), (0.1, 0.2), 0)


def _touching_right(model: RobotModel) -> IKFailed:
    return IKFailed(
        model.tcp_pose(model.configuration(None), "left"),
        (0.0, 0.0),
        0,
        status=IKStatus.SELF_COLLISION,
        collisions=(("left_arm_link4", "right_arm_link3"),),
    )


def test_candidates_go_least_turn_then_twin_then_other_arm_parked(
    library: SkillLibrary, model: RobotModel
) -> None:
    touching = _touching_right(model)
    script: dict[Call, float | CompileError] = {
        ("left", False, None, 1): CollisionRisk(1, "left_gripper_link", "box", 3, "lift",
                                                0.001, 0.005),
        ("left", False, 1, 0): touching,
    }
    planner = ScriptedPlanner(model, script)
    run = _run(library, 2)
    outcomes = ArmPolicy(planner).arm_outcomes(run, WorldState.at_start(model), "left", None)
    # The least-turn grasp took twin 0: its twin 1 next; that one met the right arm, so the
    # right arm parks (and the least-turn grasp is tried again) rather than another twin.
    assert [o.candidate for o in outcomes] == [
        Candidate("left", False, None),
        Candidate("left", False, 1),
        Candidate("left", True, None),
    ]
    assert [o.status for o in outcomes] == [
        OutcomeStatus.FAILED, OutcomeStatus.FAILED, OutcomeStatus.PLANNED
    ]
    assert outcomes[1].blocked_by("right") and not outcomes[0].blocked_by("right")
    assert outcomes[-1].cost == 2.25  # two steps at 1.0, and 0.25 to park the right arm
    assert planner.calls == [
        ("left", False, None, 0), ("left", False, None, 1), ("left", False, 1, 0),
        ("left", True, None, 0), ("left", True, None, 1),
    ]


def test_what_the_hand_carries_meeting_the_other_arm_parks_that_arm(
    library: SkillLibrary, model: RobotModel
) -> None:
    # The carton the left hand lifts comes within the margin of the right gripper (the
    # right fingers closed on what they hold no longer meet the left arm first): the right
    # arm is in the way, as if the arms had touched.
    met = CollisionRisk(1, "juice carton", "right_gripper_link", 60, "post_grasp", -0.0002,
                        0.005)
    planner = ScriptedPlanner(model, {("left", False, None, 1): met})
    outcomes = ArmPolicy(planner).arm_outcomes(_run(library, 2), WorldState.at_start(model),
                                               "left", None)
    assert outcomes[0].blocked_by("right") and not outcomes[0].blocked_by("left")
    assert [o.candidate for o in outcomes] == [
        Candidate("left", False, None), Candidate("left", True, None)]
    assert outcomes[-1].status is OutcomeStatus.PLANNED


def test_a_costlier_candidate_is_pruned_as_an_outcome_not_an_exception(
    library: SkillLibrary, model: RobotModel
) -> None:
    run = _run(library, 3)
    planner = ScriptedPlanner(model, {})
    policy = ArmPolicy(planner)
    candidate = Candidate("right", False, None)
    outcome = policy.outcome(candidate, run, WorldState.at_start(model), 0.0, {}, best=1.5)
    # 1.0 after step 0, 2.0 after step 1: at least the best, so step 2 is never planned.
    assert isinstance(outcome, Outcome) and outcome.status is OutcomeStatus.PRUNED
    assert outcome.cost == 2.0 and outcome.error is None
    assert outcome.failure is not None
    assert outcome.failure.why == "costs at least 2.00 after step 1, more than 1.50"
    assert planner.calls == [("right", False, None, 0), ("right", False, None, 1)]
    # The last step is never pruned: a whole run has its cost, however high.
    whole = policy.outcome(candidate, run[:2], WorldState.at_start(model), 0.0, {}, best=1.5)
    assert whole.status is OutcomeStatus.PLANNED and whole.cost == 2.0


def test_the_cheapest_arm_wins_and_the_other_says_what_it_costs(
    library: SkillLibrary, model: RobotModel
) -> None:
    run = _run(library, 3)
    script: dict[Call, float | CompileError] = {
        ("left", False, None, 0): 0.5, ("left", False, None, 1): 0.5, ("left", False, None, 2): 0.5
    }
    world = WorldState.at_start(model)
    for order in (["left", "right"], ["right", "left"]):
        choice = ArmPolicy(ScriptedPlanner(model, script)).choose(run, world, order)
        assert (choice.arm, choice.flip, choice.park_other) == ("left", None, False)
        assert sorted(choice.plans) == [0, 1, 2]
        if order[0] == "left":
            # Tried second, the right arm stops at 2.0 after step 1, before step 2.
            assert choice.costs == {"left": 1.5, "right": 2.0}
            assert choice.reasons == {"right": "costs at least 2.00 after step 1, more than 1.50"}
        else:
            assert choice.costs == {"right": 3.0, "left": 1.5}
            assert choice.reasons == {}


def test_a_tie_goes_to_the_arm_tried_first(library: SkillLibrary, model: RobotModel) -> None:
    run = _run(library, 1)  # one step: nothing to prune, both arms have a cost
    choice = ArmPolicy(ScriptedPlanner(model, {})).choose(
        run, WorldState.at_start(model), ["right", "left"]
    )
    assert choice.arm == "right" and choice.costs == {"right": 1.0, "left": 1.0}


def test_a_pruned_arm_gives_only_its_cost_as_its_reason(
    library: SkillLibrary, model: RobotModel
) -> None:
    run = _run(library, 3)
    script: dict[Call, float | CompileError] = {
        ("left", False, None, 0): _unreachable(model), ("left", False, 1, 0): 3.5,
    }
    planner = ScriptedPlanner(model, script)
    choice = ArmPolicy(planner).choose(run, WorldState.at_start(model), ["right", "left"])
    # The left arm's least-turn grasp failed; its twin cost 3.5 at step 0, more than the
    # right arm's whole run: that alone is said, and the twin's later steps never planned.
    assert choice.arm == "right" and choice.costs == {"right": 3.0, "left": 3.5}
    assert choice.reasons == {"left": "costs at least 3.50 after step 0, more than 3.00"}
    assert planner.calls[3:] == [("left", False, None, 0), ("left", False, 1, 0)]


def test_no_arm_that_can_do_it_is_a_step_failed_naming_each_arms_tries(
    library: SkillLibrary, model: RobotModel
) -> None:
    run = _run(library, 2)
    error = _unreachable(model)
    script: dict[Call, float | CompileError] = {
        ("left", False, None, 0): error, ("left", False, 1, 0): error,
        ("right", False, None, 1): error,
    }
    world = WorldState.at_start(model)
    with pytest.raises(StepFailed) as caught:
        ArmPolicy(ScriptedPlanner(model, script)).choose(run, world, ["right", "left"])
    assert str(caught.value) == (
        "step 0 (Grasp) failed: no free arm can do it on lego and the steps that keep that "
        f"object; left: step 0 (Grasp): {error}; then step 0 (Grasp): {error}; "
        f"right: step 1 (MoveTo): {error}; then step 1 (MoveTo): {error}"
    )
    with pytest.raises(StepFailed) as nobody:
        ArmPolicy(ScriptedPlanner(model, {})).choose(run, world, [])
    assert str(nobody.value).endswith("that object; no arm is free")


def test_on_the_real_planner_the_nearest_arm_goes_first_and_a_costlier_one_is_pruned(
    library: SkillLibrary, model: RobotModel
) -> None:
    lego = cylinder("red lego", 0.42, 0.15, 0.02, 0.04)
    run = [
        grounded(library, request_for_step(library, "Grasp", lego.name, meta="Pick"),
                 top_grasp(lego), lego, index=0),
        lift_step(library, lego, 1),
    ]
    compiler = ProgramCompiler(library, model)
    world = WorldState.at_start(model)
    choice = compiler.choose_arm(run, world, ["right", "left"])
    # The left tool is nearest the lego: tried first whatever the order given.
    assert list(choice.costs) == ["left", "right"]
    assert choice.arm == "left" and choice.costs["right"] is None
    assert choice.reasons["right"].startswith("step 0 (Grasp): IK failed (not_converged)")
    assert sorted(choice.plans) == [0, 1] and not choice.park_other
    # Against a best it cannot beat, the left arm stops after its first step, said so.
    policy = compiler.policy
    stopped = policy.outcome(Candidate("left", False, None), run, world, 0.0, {}, best=0.5)
    first = policy.planner.cost([stopped_path for _, stopped_path in choice.plans.values()][:1])
    assert stopped.status is OutcomeStatus.PRUNED and stopped.cost == first
    assert stopped.failure is not None
    assert stopped.failure.why == f"costs at least {first:.2f} after step 0, more than 0.50"


class _LookingAhead(ScriptedPlanner):
    """Step 1 cannot be followed from where step 0 leaves the arm unless step 0 was planned
    looking ahead to step 1's first lines."""

    def __init__(self, model: RobotModel) -> None:
        super().__init__(model, {})
        self.entered = False
        self.lookaheads: list[tuple[int, tuple[str, ...]]] = []

    def plan(self, step, arm, state, flip=None, lookahead=()):  # type: ignore[no-untyped-def]
        self.lookaheads.append((step.index, tuple(lookahead)))
        if step.index == 0 and lookahead:
            self.entered = True
        if step.index == 1 and not self.entered:
            raise _unreachable(self.model)
        return super().plan(step, arm, state, flip)

    def leading_lines(self, step, arm, state):  # type: ignore[no-untyped-def]
        return ("tilt",) if step.index == 1 else ()


def test_a_step_that_fails_from_where_the_step_before_left_the_arm_is_entered_for(
    library: SkillLibrary, model: RobotModel
) -> None:
    planner = _LookingAhead(model)
    outcomes = ArmPolicy(planner).arm_outcomes(_run(library, 2), WorldState.at_start(model),
                                               "left", None)
    assert [o.status for o in outcomes] == [OutcomeStatus.PLANNED]
    # Step 1 failed, step 0 was planned again looking ahead to step 1's lines, and step 1
    # then planned from there.
    assert planner.lookaheads == [(0, ()), (1, ()), (0, ("tilt",)), (1, ())]
