"""The offline agent: knowledge from data files, joint vs independent generation."""

import shutil
from pathlib import Path

import pytest

from maniskill.dsl.loader import load_library
from maniskill.exceptions import FillError
from maniskill.fill.fill_request import FillRequest, Kappa
from maniskill.fill.filler import request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.fill.offline_knowledge import KNOWLEDGE_DIR, load_knowledge
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir


@pytest.fixture(scope="module")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


@pytest.fixture(scope="module")
def agent() -> OfflineAgent:
    return OfflineAgent()


def contract_for(library: SkillLibrary, agent: OfflineAgent, request: FillRequest) -> dict:
    return agent.fill_contract(library.atomic[request.skill], request.seen_by_agents()).data


def test_grasp_inside_pour_pinches_the_rim_leaning_toward_the_lip(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    joint = contract_for(
        library, agent, request_for_step(library, "Grasp", "black cup", meta="Pour")
    )
    alone = contract_for(
        library, agent, request_for_step(library, "Grasp", "black cup", meta="Pour", ablation="a2")
    )
    assert joint["normal"] == {"constraint": "range", "tolerance_deg": 20.0,
                               "range_deg": [25.0, 35.0], "reference": "world_z"}
    assert joint["keypoints"]["grasp_left"]["description"] == (
        "the point of the black cup's rim farthest from the robot, on its outer face"
    )
    assert joint["keypoints"]["grasp_right"]["description"] == (
        "the point of the same rim section on the inner face, opposite grasp_left"
    )
    assert alone["normal"] == {"constraint": "upright", "tolerance_deg": 20.0}
    assert alone["keypoints"]["grasp_left"]["description"] == (
        "the point of the black cup's rim farthest to the left, seen from the robot"
    )


def test_a_carry_that_a_tilt_follows_settles_higher_over_the_target(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    move = library.atomic["MoveTo"]
    contract = {"keypoints": {}, "normal": {"constraint": "none"}}

    def settle(meta: str) -> str:
        request = request_for_step(library, "MoveTo", "black cup", meta=meta, target="brown box")
        stages = agent.fill_skill(move, contract, request.seen_by_agents(), library).data[
            "stages"]
        return str(stages["settle"]["offset"])

    # The cup tipped about its rim's diameter dips below where it was held: room for it.
    assert (settle("Pour"), settle("Place")) == ("medium", "close")


def test_what_hangs_from_the_hand_is_lifted_and_left_a_little(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    contract = {"keypoints": {}, "normal": {"constraint": "none"}}

    def offsets(skill: str, obj: str, kappa: Kappa | None = None) -> dict[str, str | None]:
        stages = agent.fill_skill(library.atomic[skill], contract, FillRequest(skill, obj,
                                  kappa=kappa), library).data["stages"]
        return {name: stage["offset"] for name, stage in stages.items()}

    # A towel (large, deformable) hangs its own size below the pinch: its lift and the
    # hand's retreats stay close, where a large rigid object's go far.
    assert offsets("MoveTo", "towel")["lift_clear"] == "close"
    assert offsets("MoveTo", "box")["lift_clear"] == "far"
    assert offsets("Release", "towel")["withdraw"] == "close"
    assert offsets("Release", "box")["withdraw"] == "far"
    towel = offsets("Grasp", "towel")
    assert (towel["post_grasp"], towel["retract"], towel["pre_grasp2"]) == ("close", "close",
                                                                           "far")
    rigid = offsets("Grasp", "towel", Kappa(rigidity="rigid"))
    assert (rigid["post_grasp"], rigid["retract"]) == ("far", "far")
    # A fold turns a flap over the cloth: up by about the flap, and down onto the cloth,
    # where the same primitive carrying over a target goes far, then settles medium.
    moveto = offsets("MoveTo", "towel")
    assert (moveto["fold_over"], moveto["fold_down"]) == ("medium", "close")
    assert (moveto["transit"], moveto["settle"]) == ("far", "medium")


def test_grasp_inside_unscrew_is_top_down_on_the_cap(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    request = request_for_step(library, "Grasp", "bottle", meta="Unscrew", hints=("cap",))
    joint = contract_for(library, agent, request)
    alone = contract_for(
        library,
        agent,
        request_for_step(library, "Grasp", "bottle", meta="Unscrew", hints=("cap",), ablation="a2"),
    )
    assert joint["normal"]["constraint"] == "upright"
    assert joint["keypoints"]["grasp_right"]["description"] == (
        "the point on the right edge of the bottle's cap's top, opposite grasp_left"
    )
    # Alone, the bottle family's grasp: from above too, by the cap's sides, not at the edge
    # of its top, where the turn that follows holds it.
    assert alone["normal"]["constraint"] == "upright"
    assert alone["keypoints"]["grasp_left"]["description"] == (
        "a point on the left side of the bottle's cap, seen from the robot"
    )
    assert alone["keypoints"] != joint["keypoints"]


def test_a2_hides_only_the_meta_skill_context() -> None:
    request = FillRequest(
        "Grasp",
        "cup",
        meta="Pour",
        index=0,
        downstream=("MoveTo(held, @above target)",),
        hints=("handle",),
        ablation="a2",
    )
    seen = request.seen_by_agents()
    assert (seen.meta, seen.index, seen.downstream, seen.hints) == (None, None, (), ("handle",))
    assert request.seen_by_agents().identity() != FillRequest("Grasp", "cup").identity()


def test_rotate_pivot_and_axis_depend_on_the_mode(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    tilt = contract_for(
        library, agent, request_for_step(library, "Rotate", "cup", meta="Pour", target="box")
    )
    assert tilt == {
        "keypoints": {
            "pivot": {"role": "held", "description": "the point of the cup's rim nearest the box"}
        },
        "normal": {"constraint": "none"},
    }
    turn = contract_for(
        library, agent, request_for_step(library, "Rotate", "jar", meta="Unscrew", hints=("lid",))
    )
    assert turn["keypoints"]["pivot"]["description"] == "the centre of the jar's lid's top"
    assert turn["normal"] == {"constraint": "upright", "tolerance_deg": 20.0}


def test_fold_pins_the_cloth_and_grasps_its_edge(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    press = contract_for(library, agent, request_for_step(library, "Press", "towel", meta="Fold"))
    grasp = contract_for(library, agent, request_for_step(library, "Grasp", "towel", meta="Fold"))
    moveto = contract_for(
        library, agent, request_for_step(library, "MoveTo", "towel", meta="Fold", target="towel")
    )
    assert press["keypoints"]["press_point"]["description"] == (
        "the point of the towel's top farthest from the robot on its left half"
    )
    assert grasp["keypoints"]["grasp_left"]["description"] == (
        "a point on the top face of the towel at its edge farthest to the right"
    )
    assert grasp["keypoints"]["grasp_right"]["description"] == (
        "the point of the top face two finger-widths farther in than grasp_left"
    )
    assert moveto["keypoints"]["target_point"]["description"] == (
        "the centre line of the towel"
    )


def test_part_hints_move_the_grasp_to_the_part(library: SkillLibrary, agent: OfflineAgent) -> None:
    contract = contract_for(
        library, agent, request_for_step(library, "Grasp", "penguin", meta="Pick", hints=("head",))
    )
    assert contract["keypoints"]["grasp_left"]["description"] == (
        "a point on the left side of the penguin's head, seen from the robot"
    )


@pytest.mark.parametrize(
    ("name", "kappa", "family", "source"),
    [
        ("black cup", None, "cup", "name"),
        ("water bottle", None, "bottle", "name"),
        ("allen key", None, "elongated", "name"),
        ("thingamajig", None, "default", "default"),
        ("thingamajig", Kappa(shape="cone"), "cone", "given"),
        ("black cup", Kappa(size="large"), "cup", "given"),
    ],
)
def test_object_facts_come_from_kappa_then_name_then_default(
    name: str, kappa: Kappa | None, family: str, source: str
) -> None:
    facts = load_knowledge().object_facts(name, kappa)
    assert (facts.family.name, facts.source) == (family, source)


def test_skill_agent_scales_classes_with_size_and_contract(
    library: SkillLibrary, agent: OfflineAgent
) -> None:
    grasp = library.atomic["Grasp"]

    def stages(obj: str, normal: str, kappa: Kappa | None = None) -> dict:
        contract = {"keypoints": {}, "normal": {"constraint": normal, "tolerance_deg": 20.0}}
        request = FillRequest("Grasp", obj, kappa=kappa)
        return agent.fill_skill(grasp, contract, request, library).data["stages"]

    medium = stages("black cup", "upright")
    assert {k: (v["offset"], v["tolerance"]) for k, v in medium.items()} == {
        "pre_grasp2": ("far", "loose"),
        "pre_grasp1": ("close", "moderate"),
        "grasp": (None, "precise"),
        "post_grasp": ("medium", "moderate"),
        "retract": ("medium", "moderate"),
    }
    assert stages("black cup", "horizontal")["pre_grasp2"]["offset"] == "medium"
    small = stages("pen", "upright")
    assert (small["pre_grasp2"]["offset"], small["post_grasp"]["offset"]) == ("medium", "close")
    large = stages("black cup", "upright", Kappa(size="large"))
    assert large["pre_grasp1"]["offset"] == "medium"


def test_blank_press_depth_is_chosen_by_size(library: SkillLibrary, agent: OfflineAgent) -> None:
    press = library.atomic["Press"]
    contract = {"keypoints": {}, "normal": {"constraint": "upright", "tolerance_deg": 15.0}}
    filled = agent.fill_skill(press, contract, FillRequest("Press", "button"), library).data
    assert filled["stages"]["press"]["params"] == {"depth": {"value": 0.005, "unit": "m"}}


def test_broken_knowledge_is_a_clear_error(tmp_path: Path) -> None:
    (tmp_path / "shape_families.yaml").write_text("families: {}\n")
    with pytest.raises(FillError) as caught:
        load_knowledge(tmp_path)
    assert str(caught.value).startswith(
        f"offline agent knowledge {tmp_path}/context_rules.yaml is broken: [Errno 2]")
    for name in ("context_rules.yaml", "class_choice.yaml"):
        (tmp_path / name).write_text("rules: []\n")
    with pytest.raises(FillError) as caught:
        load_knowledge(tmp_path)  # shape_families.yaml lacks its fields
    assert str(caught.value).startswith(f"offline agent knowledge in {tmp_path} is broken:")


def test_a_key_twice_in_knowledge_is_refused(tmp_path: Path) -> None:
    for name in ("shape_families.yaml", "context_rules.yaml", "class_choice.yaml"):
        shutil.copy(KNOWLEDGE_DIR / name, tmp_path / name)
    choice = tmp_path / "class_choice.yaml"
    choice.write_text(choice.read_text() + "tolerance_without_offset: loose\n")
    with pytest.raises(FillError) as caught:
        load_knowledge(tmp_path)
    assert str(caught.value).startswith(
        f"offline agent knowledge {choice} is broken: key 'tolerance_without_offset' appears "
        "twice in a mapping (first at line ")
