"""`msf bench sim` through typer's CliRunner: the JSON document, the text summary and a bad
scene (timings are measured, never asserted)."""

import json

from typer.testing import CliRunner

from maniskill.bench.sim_bench import cloth_scenes, swing_trajectory
from maniskill.cli.app import app
from maniskill.robot import load_robot_model

runner = CliRunner()
QUICK = ["--seconds", "0.05", "--captures", "1", "--scale", "0.1",
         "--cloth", "pick_place_cable_towel"]


def test_json_reports_physics_per_scene_and_the_cameras() -> None:
    result = runner.invoke(app, ["bench", "sim", *QUICK, "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    rigid, cloth = data["physics"]
    assert (rigid["scene"], rigid["kind"], rigid["target"]) == ("tabletop", "rigid", 10.0)
    assert (cloth["scene"], cloth["kind"], cloth["target"], cloth["met"]) == (
        "pick_place_cable_towel", "cloth", None, None)
    for speed in (rigid, cloth):
        assert speed["simulated_s"] >= 0.05
        assert speed["realtime_factor"] > 0
    render = data["render"]
    assert render["cameras"] == ["head_left", "head_right", "wrist_left", "wrist_right"]
    assert render["sizes"] == ["128x72", "128x72", "64x36", "64x36"]
    assert render["target_s"] == 0.5 and render["captures"] == 1
    assert isinstance(data["met"], bool)


def test_text_summary_says_met_or_missed_per_target() -> None:
    result = runner.invoke(app, ["bench", "sim", *QUICK])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].startswith("physics tabletop (rigid): ")
    assert "target >= 10x: met)" in lines[0] or "target >= 10x: MISSED)" in lines[0]
    assert lines[1].startswith("physics pick_place_cable_towel (cloth): ")
    assert lines[1].endswith("no target (cloth))")
    assert lines[2].startswith("cameras tabletop: head_left, head_right, wrist_left, wrist_right")
    assert "(target < 0.5 s: " in lines[2]


def test_unknown_scene_lists_the_known_ones() -> None:
    result = runner.invoke(app, ["bench", "sim", "--scene", "tabeltop", "--json"])
    assert result.exit_code == 1
    assert result.stderr.startswith("error: unknown scene 'tabeltop'; known: ")
    assert result.stdout == ""


def test_help() -> None:
    result = runner.invoke(app, ["bench", "sim", "--help"])
    assert result.exit_code == 0
    assert "Usage: msf bench sim" in result.stdout


def test_default_cloth_scenes_hold_a_cloth() -> None:
    assert "pick_place_cable_towel" in cloth_scenes()
    assert "tabletop" not in cloth_scenes()


def test_swing_is_small_and_starts_at_home() -> None:
    robot = load_robot_model()
    swing = swing_trajectory(robot, 1.0)
    home = [robot.home[robot.index(j)] for j in swing.joint_names]
    assert abs(swing.positions[0] - home).max() < 1e-12
    assert abs(swing.positions - home).max() <= 0.1 + 1e-12
