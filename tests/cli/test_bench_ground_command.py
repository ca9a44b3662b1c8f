"""`msf bench ground` through typer's CliRunner: the JSON document on one object and one
seed, and the text summary's verdicts (the resolver's errors and timings are measured,
never asserted)."""

import json

import pytest
from typer.testing import CliRunner

from maniskill.bench import ground_bench
from maniskill.bench.ground_bench import GroundBenchResult
from maniskill.cli.app import app

runner = CliRunner()


def test_json_counts_the_pairs_of_one_object() -> None:
    result = runner.invoke(app, ["bench", "ground", "--seeds", "1", "--object",
                                 "red_screwdriver", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    # 8 artifacts act on it (2 Grasp, 4 MoveTo, 2 Release), each in pick_place_tool only.
    assert (data["seeds"], data["artifacts"], data["pairs"]) == (1, 8, 8)
    assert data["resolved"] + data["refused"] == 8
    # The Grasps' two contacts and the MoveTo into the box's opening; a lift's point has no
    # object, a Release no keypoint.
    assert data["undefined"] == {"no object in the step for its role (a lift's point)": 2}
    assert data["compared"] + data["missed"] == 6
    # By library object: the suite's box (scene id brown_box) is the large one.
    assert sorted(data["per_object"]) == ["large_brown_box", "red_screwdriver"]
    assert data["not_covered"] == {} and data["unused_artifacts"] == []
    assert set(data["targets"]) == {"error_p50_mm", "grasp_error_p50_mm", "normal_p50_deg",
                                    "step_p95_ms"}
    assert data["targets"]["error_p50_mm"]["target"] == 3.0
    assert isinstance(data["met"], bool)


def test_text_summary_says_met_or_missed(monkeypatch: pytest.MonkeyPatch) -> None:
    def measured(*args: object, **kwargs: object) -> GroundBenchResult:
        return GroundBenchResult(
            1, 1, 1, 0, 1, 0, {"bead_cup grasp_right: the grasp spans N mm": 1}, 0, 0, None,
            0, 2, {"blue_towel: a cloth": 2}, {"p50": None, "p95": None, "max": None},
            {"p50": None, "p95": None, "max": None}, None,
            {"p50": None, "p95": None, "max": None}, {}, {}, {"blue_towel": "a cloth"}, [],
            [], {"error_p50_mm": {"target": 3.0, "measured": None, "met": False},
                 "step_p95_ms": {"target": 20.0, "measured": 1.5, "met": True}})

    monkeypatch.setattr(ground_bench, "run_ground_bench", measured)
    result = runner.invoke(app, ["bench", "ground", "--seeds", "1"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0] == ("1 artifacts on 1 (artifact, layout) pairs, 1 seed(s): 0 resolved, "
                        "1 refused, 0 with a fallback")
    assert "  refused 1x: bead_cup grasp_right: the grasp spans N mm" in lines
    assert "  no reference 2x: blue_towel: a cloth" in lines
    assert "  not covered: blue_towel (a cloth)" in lines
    assert "  error_p50_mm: None (target 3.0): MISSED" in lines
    assert "  step_p95_ms: 1.5 (target 20.0): met" in lines


def test_help() -> None:
    result = runner.invoke(app, ["bench", "ground", "--help"])
    assert result.exit_code == 0
    assert "Usage: msf bench ground" in result.stdout
