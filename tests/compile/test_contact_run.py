"""Runs of contact: the steps one arm does with one object, by contact mode alone."""

from maniskill.compile.contact_run import contact_run

PICK_PLACE_THEN_PRESS = [
    ("establish", "lego"),  # Grasp
    ("none", "lego"),  # MoveTo (lift)
    ("none", "lego"),  # MoveTo (over the cup)
    ("terminate", "lego"),  # Release
    ("interaction", "button"),  # Press
    ("establish", "cup"),  # Grasp
    ("maintain", "cup"),  # Rotate
]


def test_a_run_goes_from_taking_an_object_to_letting_it_go() -> None:
    assert contact_run(PICK_PLACE_THEN_PRESS, 0) == range(0, 4)


def test_from_the_middle_of_a_run_it_is_the_rest_of_it() -> None:
    assert contact_run(PICK_PLACE_THEN_PRESS, 2) == range(2, 4)


def test_letting_go_and_pressing_are_runs_of_one() -> None:
    assert contact_run(PICK_PLACE_THEN_PRESS, 3) == range(3, 4)
    assert contact_run(PICK_PLACE_THEN_PRESS, 4) == range(4, 5)


def test_a_run_not_let_go_ends_with_the_program() -> None:
    assert contact_run(PICK_PLACE_THEN_PRESS, 5) == range(5, 7)
