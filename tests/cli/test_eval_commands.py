"""`msf eval`: the smoke of every suite and method (one trial per group or task, MuJoCo
physics, the oracle grounder), its report and export, and bad input refused with exit 1
and nothing written."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory, artifacts: Path) -> Path:
    out = tmp_path_factory.mktemp("eval") / "smoke"
    result = runner.invoke(app, ["eval", "--trials", "1", "--out", str(out), "--artifacts",
                                 str(artifacts), "--json"])
    assert result.exit_code == 0, result.output
    table = json.loads(result.stdout)
    assert {s: sorted(u) for s, u in table.items()} == {
        "instance_transfer": ["bottle_cup", "bowl", "cable_towel", "cone", "lego", "pen",
                              "tool", "toy"],
        "functional": ["fold", "pour", "press", "unscrew"],
        "long_horizon": ["six_objects", "stack_cones", "task_c"]}
    assert all(sorted(m) == ["a1", "a2", "full"] and all(c["trials"] == 1 for c in m.values())
               for units in table.values() for m in units.values())
    return out


def test_every_suite_and_method_runs_and_is_reported(results: Path) -> None:
    report = runner.invoke(app, ["eval", "report", str(results)])
    assert report.exit_code == 0, report.output
    assert report.stdout.startswith("# Evaluation report\n\n45 trials in simulation (grounder "
                                    "oracle, depth noise none); methods: full, a1, a2.\n")
    assert "| bottle_cup | " in report.stdout and "| 11 Place | call 8 |" in report.stdout
    as_json = json.loads(runner.invoke(app, ["eval", "report", str(results), "--format",
                                             "json"]).stdout)
    assert as_json["trials"] == 45


def test_rerunning_skips_what_is_done(results: Path, artifacts: Path) -> None:
    before = (results / "results.sqlite").stat().st_mtime_ns
    again = runner.invoke(app, ["eval", "--trials", "1", "--out", str(results),
                                "--artifacts", str(artifacts), "--json"])
    assert again.exit_code == 0, again.output
    assert (results / "results.sqlite").stat().st_mtime_ns == before  # nothing written


def test_an_export_is_reported_as_the_folder_is(results: Path, tmp_path: Path) -> None:
    exported = tmp_path / "smoke.jsonl"
    written = runner.invoke(app, ["eval", "export", str(results), "--jsonl", str(exported)])
    assert written.stdout == f"wrote 45 trials to {exported}\n"
    lines = exported.read_text().splitlines()
    assert len(lines) == 46 and "provenance" in json.loads(lines[0])
    folder = runner.invoke(app, ["eval", "report", str(results), "--format", "csv"]).stdout
    export = runner.invoke(app, ["eval", "report", str(exported), "--format", "csv"]).stdout
    assert folder == export


def test_plots_are_drawn(results: Path, tmp_path: Path) -> None:
    drawn = runner.invoke(app, ["eval", "report", str(results), "--plots", str(tmp_path)])
    assert drawn.exit_code == 0, drawn.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["success_by_group.png",
                                                           "task_c_survival.png"]


@pytest.mark.parametrize(("args", "message"), [
    (["eval", "bogus"], "error: unknown suite 'bogus'; choose from instance_transfer, "
     "functional, long_horizon\n"),
    (["eval", "--method", "full,b1"], "error: unknown method 'b1'; choose from full, a1, a2\n"),
    (["eval", "--grounder", "perception"], "error: unknown grounder 'perception'; choose from "
     "oracle\n"),
    (["eval", "--trials", "0"], "error: --trials must be at least 1, not 0\n"),
])
def test_bad_input_is_refused_before_anything_is_written(
        tmp_path: Path, args: list[str], message: str) -> None:
    out = tmp_path / "never"
    result = runner.invoke(app, [*args, "--out", str(out)])
    assert (result.exit_code, result.stderr) == (1, message)
    assert not out.exists()


def test_an_unreachable_ray_cluster_is_refused_before_anything_is_written(
        tmp_path: Path) -> None:
    import socket

    with socket.socket() as probe:  # a port nothing listens on once it is closed
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    out = tmp_path / "never"
    result = runner.invoke(app, ["eval", "--ray", f"127.0.0.1:{port}", "--out", str(out)])
    assert result.exit_code == 1
    # ray reads 127.0.0.1 as this machine's address, shown in the parentheses.
    assert result.stderr.startswith(f"error: no Ray cluster answers at '127.0.0.1:{port}' (")
    assert f":{port}: [Errno 111] Connection refused); " in result.stderr
    assert result.stderr.endswith("start one with ray start --head, or give its address\n")
    assert not out.exists()


def test_a_folder_that_is_not_a_results_folder(tmp_path: Path) -> None:
    missing = runner.invoke(app, ["eval", "report", str(tmp_path)])
    assert (missing.exit_code, missing.stderr) == (
        1, f"error: {tmp_path}: no results here (results.sqlite is missing); run msf eval "
        "--out with this folder first\n")
