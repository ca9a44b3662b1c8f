"""Semantic checks: each error with its exact message, line and column."""

from pathlib import Path

import pytest

from maniskill.dsl.formatter import format_file
from maniskill.dsl.parser import parse_text
from maniskill.dsl.source_reader import SourceText
from maniskill.library import BLANK, CallDef, NormalDef, QuantityArg, ScaleRef, SymbolArg
from tests.dsl.conftest import LibraryWriter
from tests.dsl.library_texts import GRAB, GRAB_CONTRACT, PRELUDE, diagnostics_of, load


def errors(
    write: LibraryWriter, tmp_path: Path, skill: str, contract: str = GRAB_CONTRACT
) -> list[str]:
    return diagnostics_of(write(lib_skill=skill, lib_contract=contract), tmp_path)


def test_valid_small_library_builds_typed_records(write_library: LibraryWriter) -> None:
    library = load(write_library(lib_skill=PRELUDE + GRAB, lib_contract=GRAB_CONTRACT))
    grab = library.atomic["Grab"]
    (stage,) = grab.stages
    assert stage.args == (
        ("anchor", SymbolArg("grasp_frame", ("a", "b"))),
        ("direction", SymbolArg("approach")),
    )
    assert (stage.offset_class, stage.scale, stage.tolerance, stage.gripper, stage.touches) == (
        BLANK,
        ScaleRef("held", "height"),
        BLANK,
        "close",
        "held",
    )
    assert grab.contract.normal == NormalDef(BLANK, 20.0)
    assert grab.slots() == (
        "contract.keypoints.a.description",
        "contract.normal",
        "template.stages.near.offset",
        "template.stages.near.tolerance",
    )
    close = library.offset_classes["close"]
    assert (close.fraction, close.floor_m, close.ceiling_m) == ((0.15, 0.35), 0.01, 0.05)
    assert library.tolerance_classes["precise"].position_m == pytest.approx((0.002, 0.005))


def test_unknown_skill_in_rule_suggests_the_closest(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    text = PRELUDE + GRAB + "meta skill Take(held) = Grap(held)\n"
    assert errors(write_library, tmp_path, text) == [
        "lib.skill:19:25: unknown skill 'Grap' (did you mean 'Grab'?); known: Grab, Take"
    ]


def test_cycle_between_rules(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = (
        PRELUDE
        + GRAB
        + "meta skill A(held) = Grab(held) -> B(held)\n"
        + "meta skill B(held) = C(held)\n"
        + "meta skill C(held) = A(held)\n"
    )
    assert errors(write_library, tmp_path, text) == [
        "lib.skill:21:22: cycle between rules: A -> B -> C -> A"
    ]


def test_rule_calling_itself_is_a_cycle(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = PRELUDE + GRAB + "meta skill A(held) = Grab(held) -> A(held)\n"
    assert errors(write_library, tmp_path, text) == ["lib.skill:19:36: cycle between rules: A -> A"]


def test_duplicate_names(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = (
        PRELUDE
        + GRAB
        + 'predicate free() "again" = sensed\n'
        + "tolerance class loose = position 1 .. 2 mm, orientation 1 .. 2 deg\n"
        + "meta skill Grab(held) = Grab(held)\n"
    )
    assert errors(write_library, tmp_path, text) == [
        f"lib.skill:19:11: duplicate predicate 'free' (first declared at {tmp_path}/lib.skill:2:1)",
        "lib.skill:20:17: duplicate tolerance class 'loose' (first declared at "
        f"{tmp_path}/lib.skill:5:1)",
        f"lib.skill:21:12: duplicate skill 'Grab' (first declared at {tmp_path}/lib.skill:6:1)",
    ]


def test_duplicate_stage_field_keypoint_and_contract(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = PRELUDE + GRAB.replace("    gripper: close  touches: held\n",
                                 "    gripper: close  touches: held\n    gripper: close\n")
    contract = (
        GRAB_CONTRACT.replace(
            "  keypoint a on held: ?\n", "  keypoint a on held: ?\n  keypoint a on held: ?\n"
        )
        + "contract Grab { normal: none }\n"
    )
    assert errors(write_library, tmp_path, skill, contract) == [
        f"lib.contract:3:12: duplicate keypoint 'a' in contract 'Grab' (first at {tmp_path}"
        "/lib.contract:2:3)",
        f"lib.contract:7:10: duplicate contract for skill 'Grab' (first declared at {tmp_path}"
        "/lib.contract:1:1)",
        f"lib.skill:17:5: duplicate field 'gripper' in stage 'near' of 'Grab' (first at {tmp_path}"
        "/lib.skill:16:5)",
    ]


def test_unknown_predicate_and_arity(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("  pre: free\n", "  pre: fre, holding, holding(target)\n")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:10:8: unknown predicate 'fre' (did you mean 'free'?); known: free, holding",
        "lib.skill:10:13: predicate 'holding' takes 1 argument (object), got 0",
        "lib.skill:10:30: 'target' is not a role of 'Grab'; its roles: held",
    ]


def test_unknown_classes(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("offset: ? of", "offset: closer of").replace(
        "tolerance: ?", "tolerance: precis"
    )
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:14:13: unknown offset class 'closer' (did you mean 'close'?); known: close",
        "lib.skill:15:16: unknown tolerance class 'precis' (did you mean 'precise'?); "
        "known: loose, precise",
    ]


def test_unknown_primitive(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("approach_along(", "aproach_along(")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:13:16: unknown stage primitive 'aproach_along' (did you mean "
        "'approach_along'?); known: approach_along, hold, lift, lower_to_table, move_above_target, "
        "move_to_anchor, press_along, retract, rotate_about"
    ]


def test_primitive_parameters(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace(
        "approach_along(anchor: grasp_frame(a, b), direction: approach)",
        "approach_along(anchor: grasp_frame(a), dir: approach)",
    )
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:13:16: primitive 'approach_along' needs parameter 'direction' (direction)",
        "lib.skill:13:39: 'grasp_frame' takes 2 keypoint labels, got 1",
        "lib.skill:13:55: unknown parameter 'dir' of 'approach_along'; known: anchor, direction",
    ]


def test_parameter_values_from_closed_lists_and_units(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = PRELUDE + GRAB.replace(
        "  }\n}\n",
        "  }\n  stage t {\n"
        "    primitive: rotate_about(axis: sideways, angle: 3 m, pivot: toward_target)\n"
        "    tolerance: precise\n  }\n  stage p {\n"
        "    primitive: press_along(direction: toward_target, depth: 50 cm)\n"
        "    tolerance: precise\n  }\n}\n",
    )
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:19:35: unknown axis 'sideways'; known: tool_approach, tool_closing, "
        "world_z, across_target, surface_normal",
        "lib.skill:19:52: angle must be an angle; unit 'm' is not one of deg, rad",
        "lib.skill:19:64: unknown pivot 'toward_target'; known: tool_center, keypoint",
        "lib.skill:23:39: 'toward_target' needs a target, but 'Grab' has no 'target' role",
        "lib.skill:23:61: depth 0.5 m is outside 0 .. 0.1 m",
    ]


def test_anchor_naming_a_keypoint_the_contract_lacks(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = PRELUDE + GRAB.replace("grasp_frame(a, b)", "grasp_frame(a, c)")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:13:54: keypoint 'c' is not in the contract of 'Grab' "
        f"({tmp_path}/lib.contract:1:1); its keypoints: a, b"
    ]


def test_offset_must_match_the_primitive(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("    offset: ? of held.height\n", "").replace(
        "  }\n}\n",
        "  }\n  stage h {\n    primitive: hold()\n    offset: ? of held.girth\n"
        "    tolerance: precise\n  }\n}\n",
    )
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:12:9: primitive 'approach_along' moves by the stage's offset; give "
        "'offset: <class> of <role>.<dimension>'",
        "lib.skill:19:13: primitive 'hold' moves by no offset; leave the offset field out",
        "lib.skill:19:23: unknown dimension 'girth' (did you mean 'width'?); known: height, "
        "length, width, depth, diameter",
    ]


def test_field_values_from_closed_lists(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("contact: establish", "contact: grab").replace(
        "arms: single", "arms: both"
    ).replace("gripper: close", "gripper: shut\n    point: thumb")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:7:12: unknown contact mode 'grab'; known: none, establish, maintain, "
        "terminate, interaction",
        "lib.skill:8:9: unknown arms value 'both'; known: single, dual",
        "lib.skill:16:14: unknown gripper action 'shut'; known: open, close, keep",
        "lib.skill:17:12: unknown point 'thumb'; known: tool_center, fingertips",
    ]


def test_missing_required_fields(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("  arms: single\n", "").replace("    tolerance: ?\n", "")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:6:14: atomic skill 'Grab' has no 'arms' field",
        "lib.skill:11:9: stage 'near' of 'Grab' has no 'tolerance' field",
    ]


def test_roles_and_modes(write_library: LibraryWriter, tmp_path: Path) -> None:
    skill = PRELUDE + GRAB.replace("Grab(held)", "Grab(held, thing)").replace(
        "  verbs:", "  modes: held | up | up\n  verbs:"
    ).replace("stage near {", "stage near when down {")
    assert errors(write_library, tmp_path, skill) == [
        "lib.skill:6:25: unknown role 'thing'; known: held, target",
        "lib.skill:9:10: mode 'held' of 'Grab' is a role name; rename it",
        "lib.skill:9:22: duplicate mode 'up' of 'Grab'",
        "lib.skill:13:19: unknown mode 'down' of 'Grab'; known: up",
    ]


def test_call_arity_roles_and_modes(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = (
        PRELUDE
        + GRAB
        + "meta skill A(held) = Grab()\n"
        + "meta skill B(held) = Grab(target)\n"
        + "meta skill C(held, target?) = Grab(target)\n"
        + "meta skill D(held) = Grab(held, lift)\n"
        + "meta skill E(held) = Grab(held, @above held)\n"
        + "meta skill F(held) = Grab(held, up held)\n"
    )
    assert errors(write_library, tmp_path, text) == [
        "lib.skill:19:22: 'Grab' takes 1 role argument (held), got 0",
        "lib.skill:20:27: 'target' is not a role of 'B'; its roles: held",
        "lib.skill:21:36: optional role 'target?' of 'C' is passed to required role 'held' of "
        "'Grab'",
        "lib.skill:22:33: 'lift' is neither a role of 'D' (held) nor a mode of 'Grab' (none)",
        "lib.skill:23:22: 'Grab' takes 1 role argument (held), got 2",
        "lib.skill:23:34: unknown mode 'above' of 'Grab'; known: none declared",
        "lib.skill:24:33: mode 'up' of 'Grab' is written '@up' (msf fmt adds the '@')",
    ]


def test_contract_for_a_skill_that_does_not_exist(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    contract = GRAB_CONTRACT + "contract Grap { normal: none }\n"
    assert errors(write_library, tmp_path, PRELUDE + GRAB, contract) == [
        "lib.contract:6:10: contract for a skill that does not exist: unknown skill 'Grap' "
        "(did you mean 'Grab'?); known: Grab"
    ]


def test_contract_for_a_meta_skill(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = PRELUDE + GRAB + "meta skill Take(held) = Grab(held)\n"
    contract = GRAB_CONTRACT + "contract Take { normal: none }\n"
    assert errors(write_library, tmp_path, text, contract) == [
        "lib.contract:6:10: contracts belong to atomic skills; 'Take' is a meta skill "
        f"({tmp_path}/lib.skill:19:1)"
    ]


def test_atomic_skill_without_contract(write_library: LibraryWriter, tmp_path: Path) -> None:
    assert errors(write_library, tmp_path, PRELUDE + GRAB, "") == [
        "lib.skill:6:14: atomic skill 'Grab' has no contract; add 'contract Grab { ... }' to a "
        ".contract file"
    ]


def test_contract_problems(write_library: LibraryWriter, tmp_path: Path) -> None:
    contract = (
        "contract Grab {\n"
        "  keypoint a on target: ?\n"
        '  keypoint b on held: " "\n'
        "  normal: sideways tolerance 20 deg\n"
        "}\n"
    )
    assert errors(write_library, tmp_path, PRELUDE + GRAB, contract) == [
        "lib.contract:2:17: keypoint 'a' lies on 'target', which is not a role of 'Grab'; its "
        "roles: held",
        "lib.contract:3:3: keypoint 'b' has an empty description; write one or leave ? for "
        "the contract agent",
        "lib.contract:4:11: unknown normal constraint 'sideways'; known: upright, horizontal, "
        "none, <a> .. <b> deg from <reference>, ?",
    ]


@pytest.mark.parametrize(
    ("normal", "message"),
    [
        (
            "upright",
            "lib.contract:4:3: this normal constraint needs a tolerance, e.g. 'tolerance 15 deg'",
        ),
        ("none tolerance 5 deg", "lib.contract:4:26: normal 'none' takes no tolerance"),
        (
            "upright tolerance 5 mm",
            "lib.contract:4:29: a normal's tolerance must be an angle; "
            "unit 'mm' is not one of deg, rad",
        ),
        (
            "60 .. 30 deg from world_z tolerance 5 deg",
            "lib.contract:4:11: a normal's range "
            "must satisfy 0 <= low <= high <= 180 deg; got 60 .. 30",
        ),
        (
            "30 .. 60 deg from up tolerance 5 deg",
            "lib.contract:4:29: unknown normal reference 'up'; known: world_z, world_xy",
        ),
    ],
)
def test_normal_constraint_forms(
    write_library: LibraryWriter, tmp_path: Path, normal: str, message: str
) -> None:
    contract = GRAB_CONTRACT.replace("normal: ? tolerance 20 deg", f"normal: {normal}")
    assert errors(write_library, tmp_path, PRELUDE + GRAB, contract) == [message]


def test_contract_without_normal(write_library: LibraryWriter, tmp_path: Path) -> None:
    contract = GRAB_CONTRACT.replace("  normal: ? tolerance 20 deg\n", "")
    assert errors(write_library, tmp_path, PRELUDE + GRAB, contract) == [
        "lib.contract:1:10: contract 'Grab' has no 'normal'; give upright, horizontal, none, "
        "an angle range (e.g. 30 .. 60 deg from world_z) or ?"
    ]


def test_class_table_ranges_and_units(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = (
        PRELUDE
        + GRAB
        + "offset class far = 1.5 .. 0.75 x, floor 6 cm, ceiling 2 cm\n"
        + "offset class wide = 0.1 .. 0.2 x, floor 1 deg, ceiling 2 cm\n"
        + "tolerance class odd = position 2 .. 5 deg, orientation 2 .. 5 mm\n"
    )
    assert errors(write_library, tmp_path, text) == [
        "lib.skill:19:1: an offset fraction must satisfy 0 <= low <= high; got 1.5 .. 0.75",
        "lib.skill:19:41: floor must satisfy 0 <= floor <= ceiling; got 0.06 m and 0.02 m",
        "lib.skill:20:41: floor must be a length; unit 'deg' is not one of m, cm, mm",
        "lib.skill:21:32: position tolerance must be a length; unit 'deg' is not one of m, cm, mm",
        "lib.skill:21:56: orientation tolerance must be an angle; unit 'mm' is not one of deg, rad",
    ]


def test_declarations_in_the_wrong_kind_of_file(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = PRELUDE + GRAB + GRAB_CONTRACT
    contract = 'predicate other() "x" = sensed\n'
    assert errors(write_library, tmp_path, skill, contract) == [
        "lib.contract:1:1: a .contract file holds only contracts; move this to a .skill file",
        "lib.skill:19:1: a contract belongs in a .contract file, not a .skill file",
    ]


def test_a_verb_names_one_skill(write_library: LibraryWriter, tmp_path: Path) -> None:
    text = PRELUDE + GRAB + 'meta skill Take(held) = Grab(held)\n  verbs: "take", "Grab"\n'
    assert errors(write_library, tmp_path, text) == [
        "lib.skill:20:3: verb 'grab' of 'Take' is already a verb of 'Grab'; a verb must name "
        "one skill"
    ]


def test_all_diagnostics_of_all_files_are_reported(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = PRELUDE + GRAB.replace("pre: free", "pre: fre").replace("tolerance: ?", "tolerance: x")
    contract = GRAB_CONTRACT + "contract Nope { normal: none }\n"
    found = errors(write_library, tmp_path, skill, contract)
    assert [line.split(": ")[0] for line in found] == [
        "lib.contract:6:10",
        "lib.skill:10:8",
        "lib.skill:15:16",
    ]


def test_meta_rules_expand_through_other_meta_skills(write_library: LibraryWriter) -> None:
    text = (
        PRELUDE
        # No pre-condition: grabbing what the arm holds is a test of expansion only.
        + GRAB.replace("Grab(held)", "Grab(held, target?)").replace(
            "  verbs:", "  modes: up | over\n  verbs:"
        ).replace("  pre: free\n", "")
        + "meta skill Take(held) = Grab(held) -> Grab(held, @up)\n"
        + "meta skill Move(held, target) = Take(held) -> Grab(held, @over target)\n"
    )
    library = load(write_library(lib_skill=text, lib_contract=GRAB_CONTRACT))
    assert library.meta["Move"].atomic == (
        CallDef("Grab", (("held", "held"),), "up"),
        CallDef("Grab", (("held", "held"),), "up"),
        CallDef("Grab", (("held", "held"), ("target", "target")), "over"),
    )
    assert [str(c) for c in library.meta["Move"].atomic] == [
        "Grab(held, @up)",
        "Grab(held, @up)",
        "Grab(held, @over target)",
    ]


def test_quantity_parameters_are_in_si_units(write_library: LibraryWriter) -> None:
    text = PRELUDE + GRAB.replace(
        "  }\n}\n",
        "  }\n  stage p {\n    primitive: press_along(direction: world_down, depth: 8 mm)\n"
        "    tolerance: precise\n  }\n}\n",
    )
    stage = load(write_library(lib_skill=text, lib_contract=GRAB_CONTRACT)).atomic["Grab"].stages[1]
    depth = stage.arg("depth")
    assert isinstance(depth, QuantityArg)
    assert (depth.value, depth.unit) == (pytest.approx(0.008), "m")


def test_remaining_duplicates_and_kind_mismatches(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    skill = (
        PRELUDE.replace('predicate free() "the gripper is empty" = holds(nothing)',
                        'predicate two(a, a) "pair" = sensed')
        + GRAB.replace("Grab(held)", "Grab(held, held)")
        .replace("  arms: single\n", "  arms: single\n  arms: dual\n")
        .replace("  pre: free\n", "  pre: two(held, held)\n")
        .replace(
            "approach_along(anchor: grasp_frame(a, b), direction: approach)",
            "approach_along(anchor: 3 cm, direction: approach, direction: world_up)",
        )
        + "atomic skill Empty() {\n  contact: none\n  arms: single\n}\n"
        + "atomic skill Lower(held) {\n  contact: none\n  arms: single\n"
        + "  stage down {\n    primitive: press_along(direction: world_down, depth: deep)\n"
        + "    tolerance: precise\n  }\n}\n"
        + "meta skill Twice(held) = Grab(held, @lift lift)\n"
    )
    contract = (
        GRAB_CONTRACT.replace("  normal: ? tolerance 20 deg\n", "  normal: none\n  normal: none\n")
        + "contract Empty { normal: upright tolerance 95 deg }\n"
        + "contract Lower { normal: none }\n"
    )
    assert errors(write_library, tmp_path, skill, contract) == [
        "lib.contract:5:3: duplicate 'normal' in contract 'Grab' "
        f"(first at {tmp_path}/lib.contract:4:3)",
        "lib.contract:7:44: a normal's tolerance must be 0 .. 90 deg; got 95 deg",
        "lib.skill:2:18: duplicate parameter 'a' of predicate 'two'",
        "lib.skill:6:25: duplicate role 'held' of 'Grab'",
        "lib.skill:9:3: duplicate field 'arms' in skill 'Grab' "
        f"(first at {tmp_path}/lib.skill:8:3)",
        "lib.skill:14:39: parameter 'anchor' takes an anchor: one of current, "
        "grasp_frame(…, …), keypoint(…), target_top",
        "lib.skill:14:66: parameter 'direction' given twice",
        "lib.skill:20:14: atomic skill 'Empty' has no stages",
        "lib.skill:28:58: parameter 'depth' takes a length in m (e.g. 0.05 m) or ?",
        "lib.skill:32:38: unknown mode 'lift' of 'Grab'; known: none declared",
        "lib.skill:32:43: 'lift' is not a role of 'Twice'; its roles: held",
    ]


def test_a_repeated_field_of_a_rule_is_reported_and_kept_by_the_formatter(
    write_library: LibraryWriter, tmp_path: Path
) -> None:
    rule = 'meta skill Take(held) = Grab(held)\n  verbs: "take"\n  verbs: "seize"\n'
    assert errors(write_library, tmp_path, PRELUDE + GRAB + rule) == [
        f"lib.skill:21:3: duplicate field 'verbs' in meta skill 'Take' (first at "
        f"{tmp_path}/lib.skill:20:3)",
    ]
    parsed = parse_text(SourceText("t.skill", rule))
    assert format_file(parsed) == rule
