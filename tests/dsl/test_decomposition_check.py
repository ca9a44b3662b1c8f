"""`msf check` runs every rule through the stages' effects and the predicates' meanings: a
step whose pre-condition the steps before it leave false is reported at its call, with the
chain that made it so; stages that contradict their skill's contact mode are reported."""

from pathlib import Path

import pytest

from tests.dsl.library_texts import copy_shipped_sources, diagnostics_of, load


@pytest.fixture
def shipped(tmp_path: Path) -> Path:
    """A copy of the shipped skills and contracts, to change."""
    return copy_shipped_sources(tmp_path)


def _with(root: Path, name: str, text: str, old: str | None = None, new: str = "") -> list[Path]:
    file = root / "skills" / name
    if old is not None:
        source = file.read_text()
        assert old in source
        file.write_text(source.replace(old, new))
    else:
        file.write_text(text)
    return [root / "skills", root / "contracts"]


FOLD = "meta skill Fold(held) = Press(held, @pin) -> Grasp(held) -> MoveTo(held, @fold held)"


def test_folding_with_a_press_that_backs_off_reports_the_chain(shipped: Path) -> None:
    paths = _with(shipped, "meta.skill", "", FOLD + '\n  verbs: "fold"\n  arms: dual\n',
                  "meta skill Fold(held) = Press(held) -> Grasp(held) -> MoveTo(held, @fold held)"
                  '\n  verbs: "fold"\n')
    assert diagnostics_of(paths, shipped) == [
        "skills/meta.skill:27:55: in Fold: step 3 MoveTo(held, @fold held) needs pinned(held) "
        "(pins(object)), which the steps before it leave false: step 1 Press(held, @tap) "
        "closed on nothing at stage 'pre_press' (its arm); step 1 Press(held, @tap) touched "
        "held at stage 'press' (its arm); step 1 Press(held, @tap) stopped touching held at "
        "stage 'release_press' (its arm); step 2 Grasp(held, @lift) touched held at stage "
        "'grasp' (its arm); step 2 Grasp(held, @lift) closed on held at stage 'grasp' (its arm)",
    ]


def test_a_pin_in_a_rule_of_one_arm_is_not_a_pin_of_another_arm(shipped: Path) -> None:
    paths = _with(shipped, "meta.skill", "", '  verbs: "fold"\n  arms: dual\n',
                  '  verbs: "fold"\n')
    assert diagnostics_of(paths, shipped) == [
        "skills/meta.skill:27:61: in Fold: step 3 MoveTo(held, @fold held) needs pinned(held) "
        "(pins(object)), which the steps before it leave false: step 1 Press(held, @pin) closed "
        "on nothing at stage 'pre_press' (its arm); step 1 Press(held, @pin) touched held at "
        "stage 'press' (its arm); step 2 Grasp(held, @lift) touched held at stage 'grasp' (its "
        "arm); step 2 Grasp(held, @lift) closed on held at stage 'grasp' (its arm)",
    ]


def test_two_arms_that_are_both_busy_leave_no_arm_for_the_next_call(shipped: Path) -> None:
    rule = ("meta skill Juggle(held, target) = Press(held, @pin) -> Grasp(target) -> "
            "Grasp(held)\n  arms: dual\n")
    found = diagnostics_of(_with(shipped, "extra.skill", rule), shipped)
    assert found == [
        "skills/extra.skill:1:73: in Juggle: step 3 Grasp(held, @lift) has no free arm: the "
        "first arm touches held; the second arm holds target; step 1 Press(held, @pin) closed "
        "on nothing at stage 'pre_press' (the first arm); step 1 Press(held, @pin) touched held "
        "at stage 'press' (the first arm); step 2 Grasp(target, @lift) touched target at stage "
        "'grasp' (the second arm); step 2 Grasp(target, @lift) closed on target at stage "
        "'grasp' (the second arm)",
    ]


def test_the_shipped_fold_pins_with_one_arm_and_folds_with_the_other(shipped: Path) -> None:
    fold = load([shipped / "skills", shipped / "contracts"]).meta["Fold"]
    assert fold.arms == "dual"
    assert [str(c) for c in fold.atomic] == [
        "Press(held, @pin)", "Grasp(held, @lift)", "MoveTo(held, @fold held)"]


@pytest.mark.parametrize(("rule", "message"), [
    ("meta skill Regrab(held, target) = Grasp(held) -> Grasp(target)\n",
     "skills/extra.skill:1:50: in Regrab: step 2 Grasp(target, @lift) needs gripper_free() "
     "(holds(nothing)), which the steps before it leave false: step 1 Grasp(held, @lift) "
     "touched held at stage 'grasp' (its arm); step 1 Grasp(held, @lift) closed on held at "
     "stage 'grasp' (its arm)"),
    ("meta skill Drop(held) = Release(held) -> Release(held)\n",
     "skills/extra.skill:1:42: in Drop: step 2 Release(held) needs holding(held) "
     "(holds(object)), which the steps before it leave false: step 1 Release(held) let go "
     "of held at stage 'open' (its arm)"),
])
def test_a_step_the_steps_before_it_leave_impossible(shipped: Path, rule: str,
                                                     message: str) -> None:
    assert diagnostics_of(_with(shipped, "extra.skill", rule), shipped) == [message]


@pytest.mark.parametrize("rule", [
    # What no earlier step touched is what the rule needs from its caller.
    "meta skill Carry(held, target) = MoveTo(held, @above target) -> Release(held)\n",
    # Two arms: the second grasps while the first holds.
    "meta skill Both(held, target) = Grasp(held) -> Grasp(target)\n  arms: dual\n",
])
def test_rules_whose_steps_can_follow_each_other_pass(shipped: Path, rule: str) -> None:
    library = load(_with(shipped, "extra.skill", rule))
    assert set(library.meta) >= {"Carry"} or set(library.meta) >= {"Both"}


def test_stages_that_contradict_the_contact_mode_are_reported(shipped: Path) -> None:
    paths = _with(shipped, "grasp.skill", "", "    touches: held\n    gripper: close\n",
                  "    gripper: close\n")
    assert diagnostics_of(paths, shipped) == [
        "skills/grasp.skill:9:3: contact mode 'establish' of 'Grasp' means its stages end "
        "holding one of its roles, but in mode 'lift' its stages do otherwise: closed on "
        "nothing at stage 'grasp'",
        "skills/grasp.skill:9:3: contact mode 'establish' of 'Grasp' means its stages end "
        "holding one of its roles, but in mode 'stay' its stages do otherwise: closed on "
        "nothing at stage 'grasp'",
    ]


def test_a_symbolic_post_condition_the_stages_leave_false_is_reported(shipped: Path) -> None:
    paths = _with(shipped, "release.skill", "", "  post: gripper_free, not holding(held)",
                  "  post: holding(held)")
    # Release lets go, so the contact check passes and its post-condition cannot hold.
    assert diagnostics_of(paths, shipped) == [
        "skills/release.skill:8:3: post-condition holding(held) of 'Release' is false after "
        "its own stages: let go of held at stage 'open'",
    ]


@pytest.mark.parametrize(("declaration", "message"), [
    ('predicate wet(object) "it is wet"\n', "expected '='"),
    ('predicate wet(object) "it is wet" = damp\n',
     "unknown predicate meaning 'damp'; known: holds, pins, sensed"),
    ('predicate wet(object) "it is wet" = holds(thing)\n',
     "holds(...) of predicate 'wet' names 'thing'; it takes one of: object, nothing"),
    ('predicate wet(object) "it is wet" = sensed(object)\n', "'sensed' takes no argument"),
])
def test_every_predicate_has_a_meaning_it_can_have(shipped: Path, declaration: str,
                                                   message: str) -> None:
    found = diagnostics_of(_with(shipped, "extra.skill", declaration), shipped)
    assert len(found) == 1 and message in found[0], found


def test_a_condition_of_an_unknown_mode_and_a_touch_of_an_unknown_role(shipped: Path) -> None:
    _with(shipped, "moveto.skill", "", "pinned(held) when fold", "pinned(held) when folded")
    # (the column is the mode's, after `when`)
    paths = _with(shipped, "press.skill", "", "    touches: target\n", "    touches: cloth\n")
    assert diagnostics_of(paths, shipped) == [
        "skills/moveto.skill:11:41: unknown mode 'folded' of 'MoveTo' (did you mean 'fold'?); "
        "known: lift, above, fold, down",
        "skills/press.skill:28:14: stage 'press' of 'Press' touches 'cloth', which is not a "
        "role of 'Press' (target) nor 'nothing'",
    ]
