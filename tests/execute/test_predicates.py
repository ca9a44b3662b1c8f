"""Every declared predicate has one implementation, evaluated over Φ and measurements."""

from dataclasses import replace

import numpy as np
import pytest

from maniskill.compile.grounded_step import ObjectGeometry
from maniskill.execute.execution_state import ExecutionState
from maniskill.execute.predicates import (
    PredicateContext,
    UnimplementedPredicate,
    check_implemented,
    evaluate,
)
from maniskill.library import ConditionDef, Predicate, SkillLibrary
from maniskill.robot import RobotModel


def _context(model: RobotModel, state: ExecutionState, arm: str | None = None
             ) -> PredicateContext:
    return PredicateContext(state, arm, model, model.spec.control.fingers.force, 0.75)


def test_the_shipped_library_is_implemented(library: SkillLibrary) -> None:
    check_implemented(library)


def test_a_declared_predicate_without_implementation_is_named(library: SkillLibrary) -> None:
    extra = {**library.predicates, "wet": Predicate("wet", ("object",), "it is wet")}
    with pytest.raises(UnimplementedPredicate) as caught:
        check_implemented(replace(library, predicates=extra))
    assert str(caught.value) == (
        "the library declares predicate(s) with no implementation: wet; implemented: sensed "
        "above, lifted, pressed, reachable, rotated, visible; symbolic meanings holds, pins")


def test_holding_reads_the_fingers_against_the_contact_width(robot_model: RobotModel,
                                                             library: SkillLibrary) -> None:
    holding = library.predicates["holding"]
    start = ExecutionState.initial(robot_model.configuration(), {"left": 0.08, "right": 0.08})
    held = start.with_grasp("left", "red_lego", 0.032)
    condition = ConditionDef("holding", ("held",))
    squeezing = held.with_measured(held.q, {"left": 0.029, "right": 0.08},
                                   {"left": 10.0, "right": 0.0})
    value = evaluate(condition, holding, {"held": "red_lego"}, _context(robot_model, squeezing))
    assert value.value and value.condition == "holding(red_lego)"
    empty = held.with_measured(held.q, {"left": 0.0002, "right": 0.08},
                               {"left": 10.0, "right": 0.0})
    value = evaluate(condition, holding, {"held": "red_lego"}, _context(robot_model, empty))
    assert not value.value
    assert value.evidence == ("the left fingers at 0.2 mm (contact width 32.0 mm), effort "
                              "10.0 N: closed on nothing")
    released = evaluate(ConditionDef("holding", ("held",), negated=True), holding,
                        {"held": "red_lego"},
                        _context(robot_model, squeezing.with_release("left", np.zeros(3))))
    assert released.value and released.condition == "not holding(red_lego)"


def test_holding_accepts_fingers_anywhere_from_the_contacts_to_the_grip_width(
        robot_model: RobotModel, library: SkillLibrary) -> None:
    # A toy whose cloud spans 56 mm between the pads, grounded 45 mm across its contacts:
    # the fingers may stop at either, or between, within the tolerance.
    holding = library.predicates["holding"]
    start = ExecutionState.initial(robot_model.configuration(), {"left": 0.08, "right": 0.08})
    held = start.with_grasp("left", "rubber_duck", 0.045, grip_width=0.056)
    condition = ConditionDef("holding", ("held",))

    def at(opening: float) -> tuple[bool, str]:
        state = held.with_measured(held.q, {"left": opening, "right": 0.08},
                                   {"left": 20.0, "right": 0.0})
        value = evaluate(condition, holding, {"held": "rubber_duck"},
                         _context(robot_model, state))
        return value.value, value.evidence

    assert at(0.039)[0] and at(0.050)[0] and at(0.060)[0]
    assert at(0.030) == (False, "the left fingers at 30.0 mm (contact width 45.0 mm, grip "
                                "width 56.0 mm), effort 20.0 N: more than 12 mm from the width")


def test_reachable_and_lifted_read_the_last_grounding(robot_model: RobotModel,
                                                      library: SkillLibrary) -> None:
    predicates = library.predicates
    box = np.array([[x, y, z] for x in (0.38, 0.41) for y in (0.0, 0.03) for z in (0.75, 0.77)])
    state = ExecutionState.initial(robot_model.configuration(), {"left": 0.08, "right": 0.08})
    state = state.with_grounded({"lego": ObjectGeometry("lego", box, {})})
    ctx = _context(robot_model, state)
    reached = evaluate(ConditionDef("reachable", ("held",)), predicates["reachable"],
                       {"held": "lego"}, ctx)
    assert reached.value
    # Reach depends on the torso posture held: the runtime may move it when it fails.
    assert reached.posture_bound
    lifted = evaluate(ConditionDef("lifted", ("held",)), predicates["lifted"], {"held": "lego"},
                      ctx)
    assert not lifted.value and not lifted.posture_bound
    assert lifted.evidence == "its lowest point is 0.0 mm above the table"


def test_a_closed_empty_gripper_is_free_and_a_pinning_arm_is_busy(
        robot_model: RobotModel, library: SkillLibrary) -> None:
    predicates = library.predicates
    state = ExecutionState.initial(robot_model.configuration(), {"left": 0.0, "right": 0.08})
    free = evaluate(ConditionDef("gripper_free", ()), predicates["gripper_free"], {},
                    _context(robot_model, state, "left"))
    assert free.value and free.evidence == "the left gripper holds nothing"
    pinning = state.with_touch("left", "fold_towel")
    assert pinning.free_arms() == ("right",)
    assert pinning.world(robot_model).free_arms() == ["right"]
    pinned = evaluate(ConditionDef("pinned", ("held",)), predicates["pinned"],
                      {"held": "fold_towel"}, _context(robot_model, pinning, "right"))
    assert pinned.value and pinned.evidence == "the left arm presses 'fold_towel' in place"
    nothing = evaluate(ConditionDef("pinned", ("held",)), predicates["pinned"],
                       {"held": "fold_towel"}, _context(robot_model, state, "right"))
    assert not nothing.value
    assert nothing.evidence == "no arm that does not hold 'fold_towel' touches it"
