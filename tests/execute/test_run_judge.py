"""A run's success predicate: a listed task found by its plan, else derived from effects."""

from maniskill.execute.run_judge import derived_predicate
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.success.cone_stacked_predicate import ConeStacked
from maniskill.sim.success.in_target_predicate import InTarget
from maniskill.sim.success.sequence_predicate import Sequence


def _objects(*ids: str) -> dict[str, object]:
    library = load_object_library()
    return {i: library.get(i) for i in ids}


def test_place_into_a_container_is_in_target() -> None:
    sig = (("Pick", "red_lego", None), ("Place", "red_lego", "black_cup"))
    assert derived_predicate(sig, _objects("red_lego", "black_cup")) == InTarget("red_lego",
                                                                                 "black_cup")


def test_pouring_a_cup_puts_what_the_plan_placed_in_it_into_the_target() -> None:
    sig = (("Pick", "red_lego", None), ("Place", "red_lego", "black_cup"),
           ("Pour", "black_cup", "brown_box"))
    found = derived_predicate(sig, _objects("red_lego", "black_cup", "brown_box"))
    assert found == Sequence((InTarget("red_lego", "black_cup"),
                              InTarget("red_lego", "brown_box")))


def test_a_cone_placed_on_a_cone_is_stacked() -> None:
    sig = (("Stack", "blue_cone", "orange_cone"),)
    assert derived_predicate(sig, _objects("blue_cone", "orange_cone")) == ConeStacked(
        "blue_cone", "orange_cone")


def test_a_plan_without_a_listed_effect_has_no_predicate() -> None:
    assert derived_predicate((("Pick", "red_lego", None),), _objects("red_lego")) is None
