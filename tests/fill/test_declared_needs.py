"""Joint generation from what the skills declare: a step gets what the later steps of its
meta skill `need` of it, the provenance names the declaration, and a2 gets none of it."""

from pathlib import Path

import pytest

from maniskill.dsl.loader import load_library
from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir
from tests.dsl.library_texts import copy_shipped_sources, diagnostics_of

#: A new atomic skill with a declared need, and a rule that uses it; no other file changes.
SHAKE = '''\
atomic skill Shake(held) {
  contact: maintain
  arms: single
  verbs: "shake"
  pre: holding(held)
  post: holding(held)
  need firm_grip on held "Shaking swings the object: hold it across its body, from the side." {
    normal: horizontal
    keypoint grasp_left: "the middle of the {object}'s side nearest the robot"
    keypoint grasp_right: "the middle of the {object}'s side farthest from the robot"
  }
  stage shake {
    primitive: rotate_about(axis: tool_approach, angle: 30 deg, pivot: tool_center)
    tolerance: moderate
  }
}

meta skill ShakeUp(held) = Grasp(held) -> Shake(held)
  verbs: "shake up"
'''
SHAKE_CONTRACT = "contract Shake {\n  normal: none\n}\n"


@pytest.fixture
def sources(tmp_path: Path) -> Path:
    return copy_shipped_sources(tmp_path)


def _library(root: Path, skill: str = SHAKE) -> SkillLibrary:
    (root / "skills" / "shake.skill").write_text(skill)
    (root / "contracts" / "shake.contract").write_text(SHAKE_CONTRACT)
    return load_library([root / "skills", root / "contracts"]).library


def test_a_new_skill_with_a_declared_need_gets_joint_generation(sources: Path,
                                                                tmp_path: Path) -> None:
    library = _library(sources)
    joint = fill(request_for_step(library, "Grasp", "bottle", meta="ShakeUp"), library,
                 OfflineAgent(), tmp_path / "out").document
    contract = joint["spec"]["contract"]
    assert contract["normal"]["constraint"] == "horizontal"
    assert contract["keypoints"]["grasp_left"]["description"] == (
        "the middle of the bottle's side nearest the robot")
    assert ("need Shake.firm_grip (shake.skill:7) decided grasp_left, grasp_right, normal: "
            "Shaking swings the object: hold it across its body, from the side."
            in joint["provenance"]["notes"])
    independent = fill(request_for_step(library, "Grasp", "bottle", meta="ShakeUp",
                                        ablation="a2"), library, OfflineAgent(),
                       tmp_path / "out").document
    assert independent["spec"]["contract"] != contract
    assert not any("need " in note for note in independent["provenance"]["notes"])


def test_joint_and_independent_generation_differ_for_pour_and_unscrew(tmp_path: Path) -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    for meta, obj, need in (("Pour", "black cup", "Rotate.lip_pinch"),
                            ("Unscrew", "screw bottle", "Rotate.axial_grasp")):
        joint, independent = (
            fill(request_for_step(library, "Grasp", obj, meta=meta, ablation=ablation),
                 library, OfflineAgent(), tmp_path).document
            for ablation in ("none", "a2"))
        assert joint["spec"]["contract"] != independent["spec"]["contract"]
        assert any(note.startswith(f"need {need} ") for note in joint["provenance"]["notes"])


def test_a_need_the_grasp_before_it_cannot_meet_is_reported(sources: Path) -> None:
    paths = [sources / "skills", sources / "contracts"]
    (sources / "skills" / "shake.skill").write_text(
        SHAKE.replace("keypoint grasp_right:", "keypoint grasp_top:"))
    (sources / "contracts" / "shake.contract").write_text(SHAKE_CONTRACT)
    assert diagnostics_of(paths, sources) == [
        "skills/shake.skill:7:3: need 'firm_grip' of 'Shake' (before it in ShakeUp: "
        "Grasp(held, @lift)) describes keypoint 'grasp_top', which Grasp's contract lacks on held; "
        "its keypoints: grasp_left, grasp_right",
    ]


def test_a_need_may_ask_for_an_angle_range_and_the_grasp_is_filled_with_it(
        sources: Path, tmp_path: Path) -> None:
    library = _library(sources, SHAKE.replace("normal: horizontal",
                                              "normal: 25 .. 35 deg from world_z"))
    need = library.atomic_skill("Shake").needs[0]
    assert (need.normal, need.range_deg, need.reference) == ("range", (25.0, 35.0), "world_z")
    assert need.as_dict()["range_deg"] == [25.0, 35.0]
    joint = fill(request_for_step(library, "Grasp", "bottle", meta="ShakeUp"), library,
                 OfflineAgent(), tmp_path / "out").document
    assert joint["spec"]["contract"]["normal"] == {
        "constraint": "range", "tolerance_deg": 20.0, "range_deg": [25.0, 35.0],
        "reference": "world_z"}


def test_a_need_with_a_bad_range_or_reference_is_reported(sources: Path) -> None:
    paths = [sources / "skills", sources / "contracts"]
    for normal, message in (
            ("normal: 35 .. 25 deg from world_z",
             "skills/shake.skill:8:13: a normal's range must satisfy 0 <= low <= high <= 180 "
             "deg; got 35 .. 25"),
            ("normal: 25 .. 35 deg from world_up",
             "skills/shake.skill:8:31: unknown normal reference 'world_up' (did you mean "
             "'world_z'?); known: world_z, world_xy")):
        (sources / "skills" / "shake.skill").write_text(SHAKE.replace("normal: horizontal",
                                                                      normal))
        (sources / "contracts" / "shake.contract").write_text(SHAKE_CONTRACT)
        assert diagnostics_of(paths, sources) == [message]
