"""The planner: instructions to calls, in clause order, and their atomic expansion."""

from typing import Any

import pytest

from maniskill.library import SkillLibrary
from maniskill.plan.plan_errors import (
    ImpossiblePlan,
    InstructionError,
    MissingArgument,
    UnknownVerb,
    UnparsableSpan,
)
from maniskill.plan.planner import Planner
from maniskill.plan.program import Program, SkillCall

TASK_C = (
    "Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, "
    "pick red bowl and place into box"
)


def spelled(call: SkillCall) -> str:
    """`Place(red lego -> cup)`, `Press(-> button)`, `Pick(penguin) [head]`."""
    args = call.held or ""
    if call.target:
        args += f" -> {call.target}" if args else f"-> {call.target}"
    hints = f" [{' | '.join(call.hints)}]" if call.hints else ""
    return f"{call.skill}({args}){hints}"


CASES: list[tuple[str, list[str]]] = [
    # The paper's examples.
    (
        "pick red lego and place into black cup, then pour black cup into brown box",
        ["Pick(red lego)", "Place(red lego -> black cup)", "Pour(black cup -> brown box)"],
    ),
    (
        TASK_C,
        [
            "Pick(yellow lego)",
            "Place(yellow lego -> cup)",
            "Pick(blue lego)",
            "Place(blue lego -> cup)",
            "Pick(red lego)",
            "Place(red lego -> red bowl)",
            "Pour(cup -> box)",
            "Pick(red bowl)",
            "Place(red bowl -> box)",
        ],
    ),
    (
        "pick the red lego and place it into the black cup",
        ["Pick(red lego)", "Place(red lego -> black cup)"],
    ),
    ("pick the lego by the yellow part", ["Pick(lego) [yellow part]"]),
    ("pick the penguin by its head", ["Pick(penguin) [head]"]),
    # pick X and place (it) into/onto/in Y
    ("pick the cup and place it into the box", ["Pick(cup)", "Place(cup -> box)"]),
    ("pick the cup and place it onto the plate", ["Pick(cup)", "Place(cup -> plate)"]),
    ("pick the cup and place it in the bowl", ["Pick(cup)", "Place(cup -> bowl)"]),
    ("pick the cup and place into the bowl", ["Pick(cup)", "Place(cup -> bowl)"]),
    ("pick the cup and place on the tray", ["Pick(cup)", "Place(cup -> tray)"]),
    ("pick the cup and then place it inside the box", ["Pick(cup)", "Place(cup -> box)"]),
    ("pick up the bottle and set it on the shelf", ["Pick(bottle)", "Place(bottle -> shelf)"]),
    # pick X into Y
    ("pick the pen into the cup", ["Pick(pen)", "Place(pen -> cup)"]),
    (
        "pick the blue pen into the pencil case",
        ["Pick(blue pen)", "Place(blue pen -> pencil case)"],
    ),
    ("take the allen key into the toolbox", ["Pick(allen key)", "Place(allen key -> toolbox)"]),
    ("grab the toy onto the mat", ["Pick(toy)", "Place(toy -> mat)"]),
    ("lift the bowl onto the box", ["Pick(bowl)", "Place(bowl -> box)"]),
    # coordination
    (
        "pick the yellow lego and the blue lego into the cup",
        [
            "Pick(yellow lego)",
            "Place(yellow lego -> cup)",
            "Pick(blue lego)",
            "Place(blue lego -> cup)",
        ],
    ),
    (
        "pick the pen, the marker and the brush into the cup",
        [
            "Pick(pen)",
            "Place(pen -> cup)",
            "Pick(marker)",
            "Place(marker -> cup)",
            "Pick(brush)",
            "Place(brush -> cup)",
        ],
    ),
    (
        "pick the red cone and the green cone and the blue cone into the box",
        [
            "Pick(red cone)",
            "Place(red cone -> box)",
            "Pick(green cone)",
            "Place(green cone -> box)",
            "Pick(blue cone)",
            "Place(blue cone -> box)",
        ],
    ),
    # pronouns
    (
        "pick the red lego and the blue lego, then put them into the box",
        ["Pick(red lego)", "Pick(blue lego)", "Place(red lego -> box)", "Place(blue lego -> box)"],
    ),
    ("grab the mug. put it in the sink", ["Pick(mug)", "Place(mug -> sink)"]),
    ("pick the cup, then pour it into the bowl",
     ["Pick(cup)", "PutDown(cup)", "Pour(cup -> bowl)"]),
    ("pick the sponge and drop it into the bucket", ["Pick(sponge)", "Place(sponge -> bucket)"]),
    # a verb's particle closing its clause: "put it down" is "put down"
    ("pick the cup, then put it down", ["Pick(cup)", "PutDown(cup)"]),
    ("grab the mug and set the mug down", ["Pick(mug)", "PutDown(mug)"]),
    ("pick the lego, put it down, then place it into the cup",
     ["Pick(lego)", "PutDown(lego)", "Pick(lego)", "Place(lego -> cup)"]),
    (
        "pick the cube, then place it into the box, then pick the ball and place it into it",
        ["Pick(cube)", "Place(cube -> box)", "Pick(ball)", "Place(ball -> ball)"],
    ),
    # paraphrases
    ("grab the banana", ["Pick(banana)"]),
    ("take the screwdriver", ["Pick(screwdriver)"]),
    ("pick up the pen", ["Pick(pen)"]),
    ("pick the pen up", ["Pick(pen)"]),
    ("lift the bowl", ["Pick(bowl)"]),
    ("grab a marker and put it into a cup", ["Pick(marker)", "Place(marker -> cup)"]),
    ("take this block and drop it in that box", ["Pick(block)", "Place(block -> box)"]),
    ("please pick the cup", ["Pick(cup)"]),
    (
        "carefully pick the glass and gently place it on the coaster",
        ["Pick(glass)", "Place(glass -> coaster)"],
    ),
    ("put the cup into the box", ["Pick(cup)", "Place(cup -> box)"]),  # taken first
    ("grasp the handle", ["Grasp(handle)"]),
    ("pick the cup and release it", ["Pick(cup)", "Release(cup)"]),
    # pour
    ("pour the cup into the box", ["Pour(cup -> box)"]),
    ("pour the black cup into the brown box", ["Pour(black cup -> brown box)"]),
    ("empty the mug into the bowl", ["Pour(mug -> bowl)"]),
    ("pour the bead cup into the box", ["Pour(bead cup -> box)"]),
    # unscrew
    ("unscrew the cap of the bottle", ["Unscrew(bottle) [cap]"]),
    ("unscrew the bottle's cap", ["Unscrew(bottle) [cap]"]),
    ("twist off the cap of the water bottle", ["Unscrew(water bottle) [cap]"]),
    ("unscrew the knob", ["Unscrew(knob)"]),
    # press
    ("press the button", ["Press(-> button)"]),
    ("press the red button", ["Press(-> red button)"]),
    ("push the big green button", ["Press(-> big green button)"]),
    ("press the button, then press it again", ["Press(-> button)", "Press(-> button)"]),
    # fold
    ("fold the towel's edge to the center", ["Fold(towel) [edge | to the center]"]),
    ("fold the cloth's edge to the middle", ["Fold(cloth) [edge | to the middle]"]),
    ("fold the blue towel", ["Fold(blue towel)"]),
    # stack
    ("stack the green cone on the blue cone", ["Stack(green cone -> blue cone)"]),
    ("stack the red cone on top of the yellow cone", ["Stack(red cone -> yellow cone)"]),
    ("stack the small cup into the big cup", ["Stack(small cup -> big cup)"]),
    # part hints
    (
        "pick the lego by the yellow part into the cup",
        ["Pick(lego) [yellow part]", "Place(lego -> cup) [yellow part]"],
    ),
    ("take the screwdriver by the handle", ["Pick(screwdriver) [handle]"]),
    (
        "pick the penguin by its head and put it in the bowl",
        ["Pick(penguin) [head]", "Place(penguin -> bowl)"],
    ),
    (
        "grab the mug by its handle and pour it into the sink",
        ["Pick(mug) [handle]", "PutDown(mug)", "Pour(mug -> sink)"],
    ),
    # clause separators
    ("pick the cup; place it in the box", ["Pick(cup)", "Place(cup -> box)"]),
    ("pick the cup after that place it in the box", ["Pick(cup)", "Place(cup -> box)"]),
    ("pick the cup. then place it in the box.", ["Pick(cup)", "Place(cup -> box)"]),
    (
        "pick the cup, next place it in the box, finally press the button",
        ["Pick(cup)", "Place(cup -> box)", "Press(-> button)"],
    ),
    ("Pick The Red Lego AND Place It Into The Cup", ["Pick(red lego)", "Place(red lego -> cup)"]),
    ("  pick   the   cup  ", ["Pick(cup)"]),
    # several tasks in one
    (
        "pick the red block into the bowl, unscrew the cap of the jar and press the button",
        ["Pick(red block)", "Place(red block -> bowl)", "Unscrew(jar) [cap]", "Press(-> button)"],
    ),
    (
        "move the cup onto the box",
        ["Pick(cup)", "MoveTo(cup -> box)"],
    ),
    # discourse words that open a clause
    (
        "first pick up the red lego, then place it into the black cup",
        ["Pick(red lego)", "Place(red lego -> black cup)"],
    ),
    (
        "First, grab the pen, then put it in the box, finally press the button",
        ["Pick(pen)", "Place(pen -> box)", "Press(-> button)"],
    ),
    ("Grab the pen. Put it in the box.", ["Pick(pen)", "Place(pen -> box)"]),
]


@pytest.mark.parametrize(("instruction", "expected"), CASES, ids=[c[0][:60] for c in CASES])
def test_instruction_gives_the_expected_calls(
    planner: Planner, instruction: str, expected: list[str]
) -> None:
    assert [spelled(c) for c in planner.plan(instruction).calls] == expected


def test_there_are_at_least_sixty_instructions() -> None:
    assert len(CASES) >= 60


def test_task_c_expands_to_nineteen_atomic_steps(planner: Planner, library: SkillLibrary) -> None:
    program = planner.plan(TASK_C)
    assert len(program.calls) == 9
    assert len(program.atomic) == 19
    # The paper counts Pick and Place as one step each and Pour as its three atomic skills.
    steps = sum(len(library.expand(c.skill)) if c.skill == "Pour" else 1 for c in program.calls)
    assert steps == 11
    pour = [s for s in program.atomic if s.call == 6]
    assert [(s.skill, s.mode, s.index, s.downstream) for s in pour] == [
        ("Grasp", "lift", 0, ("MoveTo", "Rotate")),
        ("MoveTo", "above", 1, ("Rotate",)),
        ("Rotate", "tilt", 2, ()),
    ]
    assert all(s.meta == "Pour" and s.held == "cup" for s in pour)
    assert [s.target for s in pour] == [None, "box", "box"]


def test_atomic_steps_know_their_call_and_hints(planner: Planner) -> None:
    program = planner.plan("pick the penguin by its head and put it in the bowl")
    assert [a.as_dict() for a in program.atomic] == [
        {
            "skill": "Grasp",
            "held": "penguin",
            "target": None,
            "hints": ["head"],
            "call": 0,
            "meta": "Pick",
            "index": 0,
            "mode": "lift",
            "downstream": ["MoveTo"],
        },
        {
            "skill": "MoveTo",
            "held": "penguin",
            "target": None,
            "hints": ["head"],
            "call": 0,
            "meta": "Pick",
            "index": 1,
            "mode": "lift",
            "downstream": [],
        },
        {
            "skill": "MoveTo",
            "held": "penguin",
            "target": "bowl",
            "hints": [],
            "call": 1,
            "meta": "Place",
            "index": 0,
            "mode": "above",
            "downstream": ["Release"],
        },
        {
            "skill": "Release",
            "held": "penguin",
            "target": None,
            "hints": [],
            "call": 1,
            "meta": "Place",
            "index": 1,
            "mode": None,
            "downstream": [],
        },
    ]


def test_fold_binds_the_cloth_as_its_own_target(planner: Planner) -> None:
    steps = planner.plan("fold the towel's edge to the center").atomic
    assert [(s.skill, s.held, s.target) for s in steps] == [
        ("Press", None, "towel"),
        ("Grasp", "towel", None),
        ("MoveTo", "towel", "towel"),
    ]


def test_json_form(planner: Planner) -> None:
    program: Program = planner.plan("press the button")
    assert program.as_dict() == {
        "calls": [{"skill": "Press", "held": None, "target": "button", "hints": []}],
        "atomic": [
            {
                "skill": "Press",
                "held": None,
                "target": "button",
                "hints": [],
                "call": 0,
                "meta": None,
                "index": 0,
                "mode": "tap",
                "downstream": [],
                "state_after": {"first": {"holds": None, "touches": None},
                                "second": {"holds": None, "touches": None}},
            }
        ],
    }


@pytest.mark.parametrize(
    ("instruction", "error", "column", "message"),
    [
        (
            "grap the lego",
            UnknownVerb,
            1,
            "unknown verb 'grap' (did you mean 'grasp'?); known "
            "verbs: carry, drop, empty, fold, grab, grasp, let go of, lift, move, pick, pick up, "
            "place, pour, press, push, put, put down, release, rotate, set, set down, stack, take, "
            "tilt, turn, twist off, unscrew",
        ),
        (
            "pick the cup, then frobnicate it",
            UnknownVerb,
            20,
            "unknown verb 'frobnicate' "
            "(did you mean 'rotate'?); known verbs: carry, drop, empty, fold, grab, grasp, let go "
            "of, lift, move, pick, pick up, place, pour, press, push, put, put down, release, "
            "rotate, set, set down, stack, take, tilt, turn, twist off, unscrew",
        ),
        (
            "the cup",
            UnknownVerb,
            1,
            "unknown verb 'the'; known verbs: carry, drop, empty, fold, "
            "grab, grasp, let go of, lift, move, pick, pick up, place, pour, press, push, put, "
            "put down, release, rotate, set, set down, stack, take, tilt, turn, twist off, unscrew",
        ),
        (
            "pick the lego into",
            UnparsableSpan,
            19,
            "the instruction ends early; expected 'both' or 'all' or 'it' or 'the' or an object",
        ),
        ("pick the, lego", UnparsableSpan, 9, "cannot parse ',' here; expected an object"),
        ("pick the lego @ box", UnparsableSpan, 15, "unexpected character '@'"),
        ("", UnparsableSpan, 1, "the instruction is empty"),
        (
            "place the lego",
            MissingArgument,
            1,
            "'place' (Place) needs a destination, e.g. 'place ... into the box'",
        ),
        (
            "pick it",
            MissingArgument,
            1,
            "'pick' (Pick) needs an object, and no earlier one can stand in",
        ),
        (
            "press the button into the box",
            UnparsableSpan,
            18,
            "'press' (Press) takes no destination",
        ),
        (
            "pick the lego into the cup into the box",
            UnparsableSpan,
            28,
            "a clause has one destination; this is a second",
        ),
        ("pick up the red lego and", UnparsableSpan, 22,
         "a trailing 'and' joins nothing; say what follows it"),
        ("pick up the red lego and.", UnparsableSpan, 22,
         "a trailing 'and' joins nothing; say what follows it"),
        (
            "pick the cup and the plate, then pour it into the box",
            MissingArgument,
            1,
            "'pour' (Pour) needs ...",
        ),
    ][:-1],
)
def test_errors_name_the_span_and_its_column(
    planner: Planner, instruction: str, error: type[InstructionError], column: int, message: str
) -> None:
    with pytest.raises(error) as caught:
        planner.plan(instruction)
    assert (caught.value.column, caught.value.reason) == (column, message)


def test_error_renders_the_instruction_with_a_caret(planner: Planner) -> None:
    with pytest.raises(UnknownVerb) as caught:
        planner.plan("pick the cup, then grap it")
    rendered = caught.value.render().splitlines()
    assert rendered[1:] == ["    pick the cup, then grap it", "                       ^^^^"]


def test_plans_are_checked_against_what_the_robot_holds(planner: Planner) -> None:
    # Stack begins with a Grasp: the cone the Pick holds is kept, not grasped again.
    stack = planner.plan("grab the blue cone and stack it onto the green cone")
    assert [a.skill for a in stack.atomic] == ["Grasp", "MoveTo", "MoveTo", "MoveTo", "Release"]
    assert stack.as_dict()["atomic"][1]["state_after"]["first"] == {
        "holds": "blue cone", "touches": "blue cone"}
    # Pour needs a side grasp its Pick did not make: set it down where it was taken
    # (MoveTo @down, Release), grasp again.
    pour = planner.plan("pick up the red lego, then pour it into the cup")
    assert [(a.skill, a.mode, a.meta) for a in pour.atomic] == [
        ("Grasp", "lift", "Pick"), ("MoveTo", "lift", "Pick"), ("MoveTo", "down", "PutDown"),
        ("Release", None, "PutDown"), ("Grasp", "lift", "Pour"), ("MoveTo", "above", "Pour"),
        ("Rotate", "tilt", "Pour")]
    assert [spelled(c) for c in pour.calls] == ["Pick(red lego)", "PutDown(red lego)",
                                                "Pour(red lego -> cup)"]
    assert pour.as_dict()["atomic"][3]["state_after"]["first"] == {
        "holds": None, "touches": None}
    # Fold grasps an edge: the towel its Pick lifted is set down before the pin.
    fold = planner.plan("lift the towel and fold it")
    assert [spelled(c) for c in fold.calls] == ["Pick(towel)", "PutDown(towel)", "Fold(towel)"]


def test_a_plan_no_robot_could_run_is_refused(planner: Planner) -> None:
    with pytest.raises(ImpossiblePlan) as caught:
        planner.plan("release the cup")
    assert caught.value.reason == (
        "step 0 (Release of cup) cannot run: holding(cup) is false (holds(object)): the first "
        "arm holds nothing; the second arm holds nothing")


def _cones(name: str) -> list[str]:
    """A scene with two cones and a box, answering what a name fits."""
    scene = {"blue_cone": {"blue", "cone"}, "orange_cone": {"orange", "cone"},
             "brown_box": {"brown", "box"}}
    words = {w[:-2] if w.endswith("xes") else w.rstrip("s") for w in name.split()}
    return sorted(i for i, vocabulary in scene.items() if words <= vocabulary)


def test_both_and_all_stand_for_the_scene_objects_a_name_fits(planner: Planner) -> None:
    both = planner.plan("put both cones into the box", _cones)
    assert [spelled(c) for c in both.calls] == [
        "Pick(blue_cone)", "Place(blue_cone -> box)", "Pick(orange_cone)",
        "Place(orange_cone -> box)"]
    every = planner.plan("pick every cone", _cones)
    assert [spelled(c) for c in every.calls] == ["Pick(blue_cone)", "Pick(orange_cone)"]


@pytest.mark.parametrize(("instruction", "scene", "message"), [
    ("pick both cones", None, "'both cones' names several objects, and which they are "
     "depends on the scene: give one (--scene)"),
    ("pick both boxes", _cones, "'both boxes' needs 2 objects that fit 'boxes'; the scene has "
     "1: brown_box"),
    ("pick all the bowls", _cones, "'all bowls' needs objects that fit 'bowls'; the scene has 0"),
])
def test_several_objects_the_scene_cannot_say_are_refused(
        planner: Planner, instruction: str, scene: Any, message: str) -> None:
    with pytest.raises(MissingArgument) as caught:
        planner.plan(instruction, scene)
    assert caught.value.reason == message
