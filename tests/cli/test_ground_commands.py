"""`msf ground`: the README's task planned, filled and grounded on the initial world, its
keypoints printed, a GLB and one PNG per step with keypoints and camera; bad input exits 1
with the message the other commands give, a step that cannot be grounded exits 2 naming
it, and nothing is written either way."""

import io
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from maniskill.cli.app import app
from maniskill.perception.grounder import GroundingFailed, GroundingRequest
from maniskill.perception.grounding_scene_export import ROOT
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

DEFAULT = "pick the red lego and place it into the black cup"
CAMERAS = ("head_left", "head_right", "wrist_left", "wrist_right")
runner = CliRunner()


def _ground(artifacts: Path, *args: str) -> Any:
    return runner.invoke(app, ["ground", *args, "--artifacts", str(artifacts)])


@pytest.fixture(scope="module")
def grounded(artifacts: Path, tmp_path_factory: pytest.TempPathFactory
             ) -> tuple[Any, Path, Path]:
    out = tmp_path_factory.mktemp("ground")
    glb, png = out / "task.glb", out / "views"
    result = _ground(artifacts, DEFAULT, "--glb", str(glb), "--png", str(png),
                     "--scale", "0.25")
    return result, glb, png


def test_every_step_is_printed_with_its_keypoints(grounded: tuple[Any, Path, Path]) -> None:
    result, glb, png = grounded
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    steps = [line for line in lines if line.startswith("step ")]
    assert steps == ["step 0 Grasp (lift): held red_lego; grounder oracle",
                     "step 1 MoveTo (lift): held red_lego; grounder oracle",
                     "step 2 MoveTo (above): held red_lego, target black_cup; grounder oracle",
                     "step 3 Release: held red_lego; grounder oracle"]
    labels = [line.split()[0] for line in lines if " mm  normal " in line]
    assert labels == ["grasp_left", "grasp_right", "target_point"]
    assert lines[-1] == f"wrote {glb} and 8 pictures in {png}"


def test_the_glb_has_every_objects_cloud_and_the_printed_keypoints(
        grounded: tuple[Any, Path, Path]) -> None:
    result, glb, _ = grounded
    scene = trimesh.load(io.BytesIO(glb.read_bytes()), file_type="glb")
    built = build_scene(load_scene_spec(find_scene("tabletop")), 0)
    # The sampling grid is the objects' own, so the counts do not depend on where they lie.
    counts = {f"cloud {i.id}": len(sample_cloud(built, i)) for i in built.instances}
    assert {name: len(scene.geometry[name].vertices) for name in counts} == counts
    assert {f"box {i.id}" for i in built.instances} <= set(scene.graph.nodes_geometry)
    assert {"step 0 Grasp", "step 1 MoveTo", "step 2 MoveTo", "step 3 Release"} <= set(
        scene.graph.nodes)
    printed = re.search(r"target_point +at \(([-\d., ]+)\) mm", result.output)
    assert printed is not None
    position = np.array([float(v) for v in printed.group(1).split(",")]) / 1000.0
    transform, name = scene.graph["2 target_point"]
    to_base = np.linalg.inv(scene.graph[ROOT][0]) @ transform
    sphere = trimesh.transform_points(np.asarray(scene.geometry[name].vertices), to_base)
    assert sphere.mean(axis=0) == pytest.approx(position, abs=1e-4)


def test_one_picture_per_step_with_keypoints_and_camera(
        grounded: tuple[Any, Path, Path]) -> None:
    import imageio.v3 as iio

    _, _, png = grounded
    expected = {f"step{k}_{skill}_{camera}.png" for k, skill in ((0, "Grasp"), (2, "MoveTo"))
                for camera in CAMERAS}
    assert {p.name for p in png.iterdir()} == expected
    assert iio.imread(png / "step0_Grasp_head_left.png").shape[:2] == (180, 320)
    assert iio.imread(png / "step2_MoveTo_wrist_right.png").shape[:2] == (90, 160)


@pytest.mark.parametrize(("ablation", "withheld"), [("none", False), ("a1", True)])
def test_ablation_a1_withholds_the_contract_from_the_grounder(
        artifacts: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, ablation: str,
        withheld: bool) -> None:
    seen: list[GroundingRequest] = []
    ground = OracleGrounder.ground

    def spy(self: OracleGrounder, request: GroundingRequest, *args: Any) -> Any:
        seen.append(request)
        return ground(self, request, *args)

    monkeypatch.setattr(OracleGrounder, "ground", spy)
    result = _ground(artifacts, DEFAULT, "--glb", str(tmp_path / "a.glb"),
                     "--ablation", ablation)
    assert result.exit_code == 0, result.output
    assert [r.index for r in seen] == [0, 1, 2, 3]
    assert {r.withhold_contract for r in seen} == {withheld}


@pytest.mark.parametrize(("args", "message"), [
    ([DEFAULT, "--scene", "moon"],
     "error: unknown scene 'moon'; known: functional_fold, functional_pour, "),
    (["fly to the moon"],
     "error: column 1: unknown verb 'fly'; known verbs: carry, drop, empty, fold, grab, "),
    (["pick the green dragon"], "error: no object 'green dragon' in scene 'tabletop'; its "
     "objects: black_cup, blue_bowl, brown_box, penguin, red_lego, yellow_pencil"),
])
def test_bad_input_is_exit_1_and_writes_nothing(artifacts: Path, tmp_path: Path,
                                                args: list[str], message: str) -> None:
    glb, png = tmp_path / "out.glb", tmp_path / "views"
    result = _ground(artifacts, *args, "--glb", str(glb), "--png", str(png))
    assert result.exit_code == 1
    assert message in result.output
    assert not glb.exists() and not png.exists()


def test_the_planners_refusal_is_shown_at_its_column(artifacts: Path, tmp_path: Path) -> None:
    result = _ground(artifacts, "fly to the moon", "--glb", str(tmp_path / "out.glb"))
    assert result.output.splitlines()[1:] == ["    fly to the moon", "    ^^^"]


def test_output_paths_are_refused_before_anything_runs(artifacts: Path, tmp_path: Path) -> None:
    wrong = _ground(artifacts, DEFAULT, "--glb", str(tmp_path / "out.gltf"))
    assert wrong.exit_code == 1
    assert f"error: --glb {tmp_path / 'out.gltf'}: not a .glb file; it is written as GLB" \
        in wrong.output
    afile = tmp_path / "views"
    afile.write_text("")
    refused = _ground(artifacts, DEFAULT, "--glb", str(tmp_path / "out.glb"), "--png",
                      str(afile))
    assert refused.exit_code == 1
    assert f"error: --png {afile}: is not a folder" in refused.output
    missing = tmp_path / "no" / "views"
    gone = _ground(artifacts, DEFAULT, "--glb", str(tmp_path / "out.glb"), "--png",
                   str(missing))
    assert f"error: --png {missing}: folder '{missing.parent}' does not exist" in gone.output
    assert not (tmp_path / "out.glb").exists()


def test_a_step_that_cannot_be_grounded_is_exit_2_naming_it(
        artifacts: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    ground = OracleGrounder.ground

    def blind(self: OracleGrounder, request: GroundingRequest, *args: Any) -> Any:
        if request.index == 2:
            raise GroundingFailed(2, "the target object 'black_cup'",
                                  "fewer than 20 points of it are seen")
        return ground(self, request, *args)

    monkeypatch.setattr(OracleGrounder, "ground", blind)
    glb, png = tmp_path / "out.glb", tmp_path / "views"
    result = _ground(artifacts, DEFAULT, "--glb", str(glb), "--png", str(png))
    assert result.exit_code == 2
    assert result.output.strip() == ("error: step 2: cannot ground the target object "
                                     "'black_cup': fewer than 20 points of it are seen")
    assert not glb.exists() and not png.exists()
