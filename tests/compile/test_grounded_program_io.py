"""Grounded program files: round trip, and bad files named by file and field."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from maniskill.compile.grounded_program_io import (
    GroundedFileError,
    load_grounded_program,
    write_grounded_program,
)
from maniskill.library import SkillLibrary

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "grounded" / "pick_red_lego.yaml"


def test_the_example_loads_with_its_artifacts(library: SkillLibrary) -> None:
    steps, holding, metadata = load_grounded_program(EXAMPLE, library)
    assert [s.skill for s in steps] == ["Grasp", "MoveTo", "MoveTo", "Release"]
    assert metadata == {"instruction": "pick the red lego into the brown box"}
    assert holding == {}
    grasp = steps[0]
    assert grasp.artifact["metadata"]["object"] == "red lego"
    assert grasp.artifact_hash.startswith("sha256:")
    assert [k.label for k in grasp.keypoints] == ["grasp_left", "grasp_right"]
    assert grasp.held is not None and grasp.held.dimensions["height"] == pytest.approx(0.04)


def test_write_then_load_round_trips(library: SkillLibrary, tmp_path: Path) -> None:
    steps, _, _ = load_grounded_program(EXAMPLE, library)
    artifacts = [
        EXAMPLE.parent / yaml.safe_load(EXAMPLE.read_text())["steps"][i]["artifact"]
        for i in range(len(steps))
    ]
    copy = tmp_path / "copy.yaml"
    write_grounded_program(copy, list(steps), artifacts, {"instruction": "x"}, {"cup": "left"})
    again, holding, _ = load_grounded_program(copy, library)
    assert holding == {"cup": "left"}
    for a, b in zip(steps, again, strict=True):
        assert a.artifact_hash == b.artifact_hash
        np.testing.assert_allclose(
            a.keypoints[0].position if a.keypoints else 0.0,
            b.keypoints[0].position if b.keypoints else 0.0,
        )


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda d: d.update(kind="Other"), "not a maniskill/v1 GroundedProgram document"),
        (
            lambda d: d["steps"][0].update(skill="Grab"),
            "field 'steps[0].skill': 'Grab' is not one of: Grasp, MoveTo, Press, Release, Rotate",
        ),
        (
            lambda d: d["steps"][0]["keypoints"][0].update(position=[0.4, 0.1]),
            "field 'steps[0].keypoints[0].position': expected 3 items, got 2",
        ),
        (
            lambda d: d["steps"][0].update(artifact=d["steps"][1]["artifact"]),
            "field 'steps[0].artifact': is a MoveTo artifact, not Grasp",
        ),
        (
            lambda d: d["holding"].update(cup="middle"),
            "field 'holding.cup': 'middle' is not one of: left, right",
        ),
    ],
)
def test_bad_files_name_the_field(library: SkillLibrary, tmp_path: Path, edit, message) -> None:  # type: ignore[no-untyped-def]
    document = yaml.safe_load(EXAMPLE.read_text())
    for step in document["steps"]:
        step["artifact"] = str((EXAMPLE.parent / step["artifact"]).resolve())
    edit(document)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(GroundedFileError) as caught:
        load_grounded_program(path, library)
    assert str(caught.value) == f"{path}: {message}"
