"""Sixty more instructions as people phrase them (discourse words, punctuation, case,
fillers, part hints, several objects), and the plans no robot could run, refused with why."""

import pytest

from maniskill.plan.plan_errors import ImpossiblePlan
from maniskill.plan.planner import Planner
from tests.plan.test_planner import spelled

PHRASINGS: list[tuple[str, list[str]]] = [
    ('grab the green bottle and put it in the box',
     ['Pick(green bottle)', 'Place(green bottle -> box)']),
    ('take the red cup, then place it on the plate',
     ['Pick(red cup)', 'Place(red cup -> plate)']),
    ('please pick up the yellow pencil',
     ['Pick(yellow pencil)']),
    ('carefully lift the blue marker',
     ['Pick(blue marker)']),
    ('pick the pen and drop it into the mug',
     ['Pick(pen)', 'Place(pen -> mug)']),
    ('first grab the cup, then pour it into the bowl',
     ['Pick(cup)', 'PutDown(cup)', 'Pour(cup -> bowl)']),
    ('pour the red paper cup into the brown box',
     ['Pour(red paper cup -> brown box)']),
    ('empty the bead cup into the box',
     ['Pour(bead cup -> box)']),
    ('unscrew the cap of the bottle',
     ['Unscrew(bottle) [cap]']),
    ("twist off the bottle's cap",
     ['Unscrew(bottle) [cap]']),
    ('unscrew the jar by its lid',
     ['Unscrew(jar) [lid]']),
    ('press the push button',
     ['Press(-> push button)']),
    ('push the red button',
     ['Press(-> red button)']),
    ('press the button, then press it again',
     ['Press(-> button)', 'Press(-> button)']),
    ('fold the towel',
     ['Fold(towel)']),
    ("fold the towel's edge to the center",
     ['Fold(towel) [edge | to the center]']),
    ('fold the cloth to the middle',
     ['Fold(cloth) [to the middle]']),
    ('stack the blue cone onto the orange cone',
     ['Stack(blue cone -> orange cone)']),
    ('stack the yellow cone on top of the blue cone',
     ['Stack(yellow cone -> blue cone)']),
    ('pick up the lego tower by its top',
     ['Pick(lego tower) [top]']),
    ('grab the teddy bear by its head',
     ['Pick(teddy bear) [head]']),
    ('pick the mug by the handle',
     ['Pick(mug) [handle]']),
    ('grasp the screwdriver by the yellow part',
     ['Grasp(screwdriver) [yellow part]']),
    ('pick the penguin and place it into the box',
     ['Pick(penguin)', 'Place(penguin -> box)']),
    ('pick the rubber duck, place it in the bowl',
     ['Pick(rubber duck)', 'Place(rubber duck -> bowl)']),
    ('pick up the wrench. put it in the box.',
     ['Pick(wrench)', 'Place(wrench -> box)']),
    ('take the allen key and set it on the plate',
     ['Pick(allen key)', 'Place(allen key -> plate)']),
    ('move the cup onto the box',
     ['Pick(cup)', 'MoveTo(cup -> box)']),
    ('carry the bottle over the bowl',
     ['Pick(bottle)', 'MoveTo(bottle -> bowl)']),
    ('pick the lego and then place it into the cup',
     ['Pick(lego)', 'Place(lego -> cup)']),
    ('pick the lego; place it into the cup',
     ['Pick(lego)', 'Place(lego -> cup)']),
    ('pick the lego, after that place it into the cup',
     ['Pick(lego)', 'Place(lego -> cup)']),
    ('pick the lego, next place it in the cup',
     ['Pick(lego)', 'Place(lego -> cup)']),
    ('pick the red lego into the black cup',
     ['Pick(red lego)', 'Place(red lego -> black cup)']),
    ('put the yellow lego inside the brown box',
     ['Pick(yellow lego)', 'Place(yellow lego -> brown box)']),
    ('place the pen into the cup',
     ['Pick(pen)', 'Place(pen -> cup)']),
    ('drop the marker in the mug',
     ['Pick(marker)', 'Place(marker -> mug)']),
    ('set the bowl on the plate',
     ['Pick(bowl)', 'Place(bowl -> plate)']),
    ('pick up the pen and the marker',
     ['Pick(pen)', 'Pick(marker)']),
    ('grab the red lego and place it into the cup, then pour the cup into the box',
     ['Pick(red lego)', 'Place(red lego -> cup)', 'Pour(cup -> box)']),
    ('first, press the button, then unscrew the cap of the bottle',
     ['Press(-> button)', 'Unscrew(bottle) [cap]']),
    ('to start, grab the towel',
     ['Pick(towel)']),
    ('pick the cone and stack it onto the green cone',
     ['Pick(cone)', 'Stack(cone -> green cone)']),
    ('put the towel on the table',
     ['Pick(towel)', 'Place(towel -> table)']),
    ('pick the cup, pour it into the bowl, then place it on the plate',
     ['Pick(cup)', 'PutDown(cup)', 'Pour(cup -> bowl)', 'Place(cup -> plate)']),
    ('Pick Up The Blue Bowl',
     ['Pick(blue bowl)']),
    ('pick   up   the   green   bowl',
     ['Pick(green bowl)']),
    ('now pick the cup',
     ['Pick(cup)']),
    ('pick the cup gently',
     ['Pick(cup)']),
    ('grasp the handle of the mug',
     ['Grasp(mug) [handle]']),
    ('pick the elephant and put it into the box, then press the button',
     ['Pick(elephant)', 'Place(elephant -> box)', 'Press(-> button)']),
    ('lift the towel and fold it',
     ['Pick(towel)', 'PutDown(towel)', 'Fold(towel)']),
    ('push the button and then pick the lego',
     ['Press(-> button)', 'Pick(lego)']),
    ('pick up the black usb cable and place it in the box',
     ['Pick(black usb cable)', 'Place(black usb cable -> box)']),
    ('pick the red rope then put it in the box',
     ['Pick(red rope)', 'Place(red rope -> box)']),
]

#: What both arms hold when nothing was picked yet.
EMPTY = "the first arm holds nothing; the second arm holds nothing"

REFUSED: list[tuple[str, str]] = [
    ("pick the pen, the marker and the pencil",
     "step 4 (Grasp of pencil) cannot run: no free arm (the first arm holds pen; the second "
     "arm holds marker)"),
    ("release the pen",
     f"step 0 (Release of pen) cannot run: holding(pen) is false (holds(object)): {EMPTY}"),
    ("turn the cap",
     f"step 0 (Rotate of cap) cannot run: holding(cap) is false (holds(object)): {EMPTY}"),
    ("rotate the bottle",
     f"step 0 (Rotate of bottle) cannot run: holding(bottle) is false (holds(object)): "
     f"{EMPTY}"),
    ("tilt the cup",
     f"step 0 (Rotate of cup) cannot run: holding(cup) is false (holds(object)): {EMPTY}"),
]


@pytest.mark.parametrize(("instruction", "expected"), PHRASINGS,
                         ids=[p[0][:50] for p in PHRASINGS])
def test_a_phrasing_gives_its_calls(planner: Planner, instruction: str,
                                   expected: list[str]) -> None:
    assert [spelled(c) for c in planner.plan(instruction).calls] == expected


@pytest.mark.parametrize(("instruction", "reason"), REFUSED, ids=[r[0][:50] for r in REFUSED])
def test_a_plan_no_robot_could_run_is_refused_with_why(planner: Planner, instruction: str,
                                                     reason: str) -> None:
    with pytest.raises(ImpossiblePlan) as caught:
        planner.plan(instruction)
    assert caught.value.reason == reason


def test_there_are_sixty_more() -> None:
    assert len(PHRASINGS) + len(REFUSED) >= 60
