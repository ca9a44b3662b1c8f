"""The Trajectory artifact: YAML summary + NPZ round trip, deterministic bytes, bad files."""

from pathlib import Path

import numpy as np
import pytest

from maniskill.artifacts.yaml_io import load_yaml
from maniskill.compile.trajectory import Trajectory
from maniskill.compile.trajectory_compiler import compile_plan
from maniskill.compile.trajectory_io import TrajectoryFileError, read_trajectory, write_trajectory
from tests.compile.trajectory_fixtures import pick_place_plan, robot


@pytest.fixture(scope="module")
def trajectory() -> Trajectory:
    model = robot()
    return compile_plan(
        model,
        pick_place_plan(model),
        model.home,
        artifact_hashes={"filled_skill": "sha256:12", "grounded": "sha256:34"},
    ).trajectory


def test_round_trip(tmp_path: Path, trajectory: Trajectory) -> None:
    files = write_trajectory(trajectory, tmp_path, "step_003_pick")
    assert files.summary.name == "step_003_pick.yaml" and files.samples.name == "step_003_pick.npz"
    back = read_trajectory(files.summary)
    for name in ("times", "positions", "velocities", "accelerations"):
        assert np.array_equal(getattr(back, name), getattr(trajectory, name))
    assert back.joint_names == trajectory.joint_names
    assert back.gripper_events == trajectory.gripper_events
    assert back.limits == trajectory.limits
    assert (back.step, back.skill, back.arm) == (3, "Pick", "left")
    assert back.artifact_hashes == trajectory.artifact_hashes


def test_summary_fields(tmp_path: Path, trajectory: Trajectory) -> None:
    files = write_trajectory(trajectory, tmp_path, "t")
    document = load_yaml(files.summary.read_text())
    assert list(document) == [
        "apiVersion",
        "kind",
        "source",
        "joint_names",
        "duration_s",
        "sample_count",
        "control_rate_hz",
        "limits",
        "gripper_events",
        "samples",
    ]
    assert (document["apiVersion"], document["kind"]) == ("maniskill/v1", "Trajectory")
    assert document["sample_count"] == trajectory.sample_count
    assert document["duration_s"] == pytest.approx(trajectory.duration)
    assert document["limits"]["joints"]["left_arm_joint1"] == {"velocity": 1.5, "acceleration": 4.0}
    assert [e["action"] for e in document["gripper_events"]] == ["close", "open"]
    assert document["source"]["artifact_hashes"] == {
        "filled_skill": "sha256:12",
        "grounded": "sha256:34",
    }
    assert document["samples"]["file"] == "t.npz"
    assert document["samples"]["sha256"].startswith("sha256:")


def test_writing_is_deterministic(tmp_path: Path, trajectory: Trajectory) -> None:
    first = write_trajectory(trajectory, tmp_path / "a", "t")
    model = robot()
    again = compile_plan(
        model,
        pick_place_plan(model),
        model.home,
        artifact_hashes={"grounded": "sha256:34", "filled_skill": "sha256:12"},
    )
    second = write_trajectory(again.trajectory, tmp_path / "b", "t")
    assert first.summary.read_bytes() == second.summary.read_bytes()
    assert first.samples.read_bytes() == second.samples.read_bytes()
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == ["t.npz", "t.yaml"]


def test_a_changed_npz_is_refused(tmp_path: Path, trajectory: Trajectory) -> None:
    files = write_trajectory(trajectory, tmp_path, "t")
    data = bytearray(files.samples.read_bytes())
    data[-1] ^= 0xFF
    files.samples.write_bytes(bytes(data))
    with pytest.raises(
        TrajectoryFileError,
        match=r"t\.npz: digest sha256:[0-9a-f]+ differs from "
        r"the summary's sha256:[0-9a-f]+$",
    ):
        read_trajectory(files.summary)


def test_other_documents_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text("apiVersion: maniskill/v1\nkind: FilledSkill\n")
    with pytest.raises(TrajectoryFileError) as caught:
        read_trajectory(path)
    assert str(caught.value) == f"{path}: not a maniskill/v1 Trajectory document"
    with pytest.raises(TrajectoryFileError) as caught:
        read_trajectory(tmp_path / "missing.yaml")
    assert str(caught.value) == f"{tmp_path / 'missing.yaml'}: file does not exist"
