"""The paper's library as shipped in skills/ and contracts/ (its Table I and Figure 2)."""

import pytest

from maniskill.dsl.loader import load_library
from maniskill.library import BLANK, Blank, SkillLibrary, UnknownSkill
from maniskill.resources import data_dir


@pytest.fixture(scope="module")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


def test_atomic_skills_by_contact_mode(library: SkillLibrary) -> None:
    assert {name: s.contact for name, s in library.atomic.items()} == {
        "Grasp": "establish",
        "MoveTo": "none",
        "Press": "interaction",
        "Release": "terminate",
        "Rotate": "maintain",
    }


def test_meta_skill_decompositions(library: SkillLibrary) -> None:
    assert {name: [c.skill for c in m.atomic] for name, m in library.meta.items()} == {
        "Fold": ["Press", "Grasp", "MoveTo"],
        "Pick": ["Grasp", "MoveTo"],
        "Place": ["MoveTo", "Release"],
        "Pour": ["Grasp", "MoveTo", "Rotate"],
        "PutDown": ["MoveTo", "Release"],
        "Stack": ["Grasp", "MoveTo", "MoveTo", "Release"],
        "Unscrew": ["Grasp", "Rotate"],
    }


def test_rules_pick_the_mode_of_each_step(library: SkillLibrary) -> None:
    assert [str(c) for c in library.meta["Pick"].atomic] == [
        "Grasp(held, @lift)", "MoveTo(held, @lift)"]
    assert [str(c) for c in library.meta["Pour"].atomic] == [
        "Grasp(held, @lift)",
        "MoveTo(held, @above target)",
        "Rotate(held, @tilt target)",
    ]
    assert [str(c) for c in library.meta["Unscrew"].atomic] == [
        "Grasp(held, @stay)", "Rotate(held, @turn)"]


def test_grasp_stages_in_the_papers_order(library: SkillLibrary) -> None:
    assert [s.name for s in library.atomic["Grasp"].stages] == [
        "pre_grasp2",
        "pre_grasp1",
        "grasp",
        "post_grasp",
        "retract",
    ]
    grasp = library.atomic["Grasp"].stages[2]
    assert (grasp.tolerance, grasp.gripper) == ("precise", "close")


def test_every_atomic_skill_has_its_contract(library: SkillLibrary) -> None:
    labels = {name: [k.label for k in s.contract.keypoints] for name, s in library.atomic.items()}
    assert labels == {
        "Grasp": ["grasp_left", "grasp_right"],
        "MoveTo": ["target_point"],
        "Press": ["press_point"],
        "Release": [],
        "Rotate": ["pivot"],
    }
    assert isinstance(library.atomic["Grasp"].contract.normal.constraint, Blank)
    assert library.atomic["Release"].contract.normal.constraint == "none"


def test_agents_fill_offsets_and_tolerances_the_expert_left_open(library: SkillLibrary) -> None:
    pre_grasp2 = library.atomic["Grasp"].stages[0]
    assert (pre_grasp2.offset_class, pre_grasp2.tolerance) == (BLANK, BLANK)
    assert "template.stages.press.params.depth" in library.atomic["Press"].slots()


def test_class_tables_follow_the_paper(library: SkillLibrary) -> None:
    assert library.offset_classes["close"].fraction == (0.15, 0.35)
    assert sorted(library.offset_classes) == ["close", "far", "medium"]
    assert sorted(library.tolerance_classes) == ["loose", "moderate", "precise"]


def test_verbs_map_to_one_skill_each(library: SkillLibrary) -> None:
    verbs = dict(library.verbs())
    assert verbs["pick up"] == "Pick"
    assert verbs["put"] == "Place"
    assert verbs["pour"] == "Pour"
    assert len(verbs) == len(list(library.verbs()))


def test_expand_of_an_atomic_skill_and_an_unknown_name(library: SkillLibrary) -> None:
    assert [str(c) for c in library.expand("MoveTo")] == ["MoveTo(held, @lift target)"]
    with pytest.raises(UnknownSkill) as caught:
        library.expand("Pik")
    assert str(caught.value) == (
        "unknown skill 'Pik' (did you mean 'Pick'?); known: Grasp, MoveTo, Press, Release, "
        "Rotate, Fold, Pick, Place, Pour, PutDown, Stack, Unscrew"
    )
