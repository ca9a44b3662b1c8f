"""Filling a whole planned program: one artifact per atomic step, in order."""

from pathlib import Path

from typer.testing import CliRunner

from maniskill.cli.app import app
from maniskill.dsl.loader import load_library
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.fill.program_filler import fill_program
from maniskill.plan.planner import plan_instruction
from maniskill.resources import data_dir

TASK_C = (
    "Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, "
    "pick red bowl and place into box"
)


def test_task_c_fills_nineteen_steps_with_their_context(tmp_path: Path) -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    program = plan_instruction(TASK_C, library)
    results = fill_program(program, library, OfflineAgent(), tmp_path)
    assert len(results) == 19
    assert len({r.path for r in results}) == 19
    pour_grasp = results[12].document
    assert (pour_grasp["metadata"]["skill"], pour_grasp["metadata"]["object"]) == ("Grasp", "cup")
    assert pour_grasp["spec"]["contract"]["normal"]["constraint"] == "range"
    rotate = results[14].document["metadata"]
    assert (rotate["skill"], rotate["mode"], rotate["target"]) == ("Rotate", "tilt", "box")
    again = fill_program(program, library, OfflineAgent(), tmp_path)
    assert {r.cache for r in again} == {"hit"}


def test_press_steps_act_on_their_target(tmp_path: Path) -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    (result,) = fill_program(
        plan_instruction("press the red button", library), library, OfflineAgent(), tmp_path
    )
    assert result.document["metadata"]["object"] == "red button"
    assert result.document["spec"]["contract"]["keypoints"]["press_point"]["description"] == (
        "the centre of the red button's top face"
    )


def test_msf_plan_fill(tmp_path: Path) -> None:
    out = tmp_path / "filled"
    result = CliRunner().invoke(
        app, ["plan", "pick the cup into the box", "--fill", "--out", str(out), "--ablation", "a2"]
    )
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[lines.index("filled (4):") + 1].startswith(f"   0  {out}/Grasp/cup--")
    assert len(list(out.rglob("*.yaml"))) == 4
    bad = CliRunner().invoke(app, ["plan", "pick the cup", "--fill", "--ablation", "a1"])
    assert bad.exit_code == 1
    assert bad.stderr == "error: unknown ablation 'a1' for filling; known: none, a2\n"
