"""`msf run` end to end: MuJoCo physics, the oracle grounder, scene files with fixed object
positions (the tabletop's task objects and tests/execute/scenes/), judged by the world."""

import os
import shutil
from abc import ABC, abstractmethod
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from maniskill.backends.backend import TABLE_FORCE_LIMIT
from maniskill.cli.app import app
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.safety import SafetyOptions
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.execute.run_failure import RunFailure, Stage
from maniskill.execute.run_session import RunRequest, run_instruction
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception.grounder import Grounder, Grounding, GroundingRequest
from maniskill.perception.observation import Observation
from maniskill.plan.plan_check import CheckedPlan
from maniskill.plan.program import SkillCall
from maniskill.robot.robot_model import RobotModel
from tests.execute.cli_runs import traced_run as _run
from tests.execute.cli_runs import traced_run_with_output

SCENES = Path(__file__).parent / "scenes"
DEFAULT = "pick the red lego and place it into the black cup"
runner = CliRunner()


def test_the_readme_pick_and_place_succeeds_judged_by_its_task(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, DEFAULT)
    assert code == 0
    assert trace["judge"] == {"predicate": "in_target", "source": "task", "task": DEFAULT}
    assert trace["world"]["passed"] and trace["believed_success"]
    assert [s["skill"] for s in trace["steps"]] == ["Grasp", "MoveTo", "MoveTo", "Release"]
    assert all(v["value"] for s in trace["steps"] for v in s["pre"] + s["post"])
    grasp = trace["steps"][0]
    assert grasp["grounding"]["grounder"] == "oracle"
    # The contract's "across its long axis" answered on the brick's cloud, step by step.
    assert grasp["grounding"]["notes"][0] == (
        "grasp_left: with room for a finger from above (502) -> clear of the objects around "
        "(502) -> along its length (324) -> the long side on the left (162) -> its outermost "
        "face (138)")
    assert grasp["trajectory"]["gripper_events"][-1]["action"] == "close"
    assert grasp["execution"]["tracking_error_rad"] < 0.05
    assert grasp["state"]["arms"][grasp["trajectory"]["arm"]]["holds"] == "red_lego"
    assert set(grasp["seconds"]) == {"ground", "pre", "compile", "execute", "post"}


def test_a_paraphrase_is_judged_by_the_same_task(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "grab the red lego and put it in the black cup")
    assert code == 0
    assert trace["judge"]["source"] == "task" and trace["judge"]["task"] == DEFAULT


def test_a_pick_and_place_into_the_box_in_a_fixed_scene(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick the red lego and place it into the brown box",
                       "--scene", str(SCENES / "run_toy_cone.yaml"))
    assert code == 0
    assert trace["judge"]["source"] == "derived" and trace["world"]["passed"]


def test_a_pick_and_place_from_another_group_the_bottle_into_the_box(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick the green bottle and place it into the brown box",
                       "--scene", str(SCENES / "run_bottle_box.yaml"))
    assert code == 0
    assert trace["judge"]["source"] == "derived" and trace["world"]["passed"]
    grasp = trace["steps"][0]
    assert grasp["state"]["arms"][grasp["trajectory"]["arm"]]["holds"] == "green_bottle"
    assert all(s["execution"]["tracking_error_rad"] < 0.05 for s in trace["steps"])


def test_a_pencil_is_grasped_with_the_fingertips_without_pressing_into_the_table(
        tmp_path: Path) -> None:
    # A 9 mm pencil lying in the pen group's scene: too low for the pads with the fingers
    # kept 6 mm over the table, so a fingertip grasp, 2 mm over it.
    code, trace = _run(tmp_path, "pick the yellow pencil into the brown box",
                       "--scene", "pick_place_pen", "--seed", "11")
    assert code == 0 and trace["world"]["passed"]
    grasp = trace["steps"][0]
    arm = grasp["trajectory"]["arm"]
    execution = grasp["execution"]
    # Squeezed with the gripper's full 20 N however thin, 1 mm or less into each side.
    assert execution["efforts_n"][arm] == pytest.approx(20.0, abs=0.5)
    assert 0.007 <= execution["openings_m"][arm] <= 0.0095
    # Within the scene check's margin of the table, never pushing on it.
    assert execution["table_force_n"] < 1.0


def test_a_rope_is_let_go_over_the_box_with_the_fingers_clear_of_its_wall(
        tmp_path: Path) -> None:
    # Layout seed 1: the rope held at its middle by the fingertips hangs little below them;
    # the settle over the box is set by the fingers, which pass 16 mm over its wall (at
    # 13 mm the arm came 3.3 mm lower and the scene check refused the settle).
    code, trace = _run(tmp_path, "pick the red rope into the brown box",
                       "--scene", "pick_place_cable_towel", "--seed", "1")
    assert code == 0 and trace["world"]["passed"]
    assert [s["skill"] for s in trace["steps"]] == ["Grasp", "MoveTo", "MoveTo", "Release"]
    grasp = trace["steps"][0]
    assert grasp["execution"]["table_force_n"] < TABLE_FORCE_LIMIT


def test_a_later_steps_check_of_a_limp_carried_rope_waits_for_the_look_after_the_lift(
        tmp_path: Path) -> None:
    # Layout seed 13: seen lying before the lift, the rope is carried as a rigid 29 x 21 cm
    # box, and the carry's first turn takes a corner into the table's margin. Lifted, its
    # ends hang back onto the table: the carry is compiled again from that look, and goes.
    code, trace = _run(tmp_path, "pick the red rope into the brown box",
                       "--scene", "pick_place_cable_towel", "--seed", "13")
    lift = trace["steps"][1]
    assert lift["deferred"]["step"] == 2
    assert lift["deferred"]["why"] == "the carried object as seen before this step"
    assert lift["deferred"]["evidence"].startswith(
        "collision risk in step 2: red_rope is ")
    assert "from table (margin 5.0 mm)" in lift["deferred"]["evidence"]
    assert trace["steps"][2]["deferred"] is None and trace["steps"][2]["failure"] is None
    assert code == 0 and trace["world"]["passed"]


def test_a_bowl_wider_than_the_opening_is_pinched_by_its_wall(tmp_path: Path) -> None:
    # Layout seed 15 of the bowl group: the 12 cm blue bowl, wider than the 100 mm opening
    # less its 10 mm margin, is taken by its rim's wall (4 mm), not across the bowl.
    code, trace = _run(tmp_path, "pick the blue bowl into the brown box",
                       "--scene", "pick_place_bowl", "--seed", "15")
    assert code == 0 and trace["world"]["passed"]
    grasp = trace["steps"][0]
    grounding = grasp["grounding"]
    assert grounding["held"]["dimensions_m"]["diameter"] > 0.09
    assert grounding["notes"] == [
        "grasp_left: the rim (896) -> with room for a finger from above (832) -> clear of the "
        "objects around (832) -> the inner face (256) -> nearest the robot (28)",
        "grasp_right: with room for a finger from above (3166) -> clear of the objects around "
        "(3166) -> the outer face (1101) -> on the same section (7)"]
    left, right = (np.array(k["position_m"]) for k in grounding["keypoints"])
    assert float(np.linalg.norm(left - right)) < 0.006  # across the wall
    arm = grasp["trajectory"]["arm"]
    # Closed on the wall with the full 20 N: the pads stop a few millimetres apart.
    assert grasp["execution"]["efforts_n"][arm] == pytest.approx(20.0, abs=0.5)
    assert 0.003 <= grasp["execution"]["openings_m"][arm] <= 0.008


def test_a_towel_lying_flat_is_pinched_on_its_top_and_dropped_into_the_box(
        tmp_path: Path) -> None:
    # Instance-transfer layout seed 11: the towel has no second layer to reach under. Its
    # top is pinched from the middle of the side nearest the robot and two finger-widths
    # farther out; the pads close with the fingertips over the table and gather a fold.
    code, trace = _run(tmp_path, "pick the blue towel into the brown box",
                       "--scene", "pick_place_cable_towel", "--seed", "11")
    assert code == 0 and trace["world"]["passed"]
    assert trace["world"]["detail"].startswith("in_target passed: ")
    grasp = trace["steps"][0]
    left, right = (np.array(k["position_m"]) for k in grasp["grounding"]["keypoints"])
    assert left[2] == pytest.approx(right[2], abs=0.001)  # both on the top face
    assert 0.04 <= float(np.linalg.norm(right - left)) <= 0.071
    arm = grasp["trajectory"]["arm"]
    # Stopped on the fold, not shut: the cloth lies between the pads.
    assert 0.0 < grasp["execution"]["openings_m"][arm] < 0.02


def test_a_pour_pinches_the_cups_rim_leaning_and_leaves_its_beads_in_the_box(
        tmp_path: Path) -> None:
    # Layout seed 0 of the pour: the 90 mm cup's far rim pinched top-down with the approach
    # leaning 30 degrees, carried with the cup's centre over the box and turned (the lean
    # now to the right arm's side, 10 degrees back toward the robot), tipped 110 degrees
    # about the pinch's closing axis, rising over the cup's dip, and held there.
    code, trace, output = traced_run_with_output(
        tmp_path, "pour the bead cup into the brown box", "--scene", "functional_pour",
        "--seed", "0")
    assert code == 0 and trace["world"]["passed"]
    assert trace["world"]["detail"].startswith("beads_in_target passed: ")
    beads = int(trace["world"]["detail"].split("; ")[1].split()[0])
    assert beads >= 8
    # The verdict latched at the first period with 8 in; the rest were still falling.
    final = int(trace["world"]["final"].split("; ")[1].split()[0])
    assert final >= beads and trace["world"]["final"].startswith("beads_in_target passed: ")
    if final != beads:  # msf run says both
        assert (f"  at the end (the verdict latched when it first held): "
                f"{trace['world']['final']}") in output.splitlines()
    assert [s["skill"] for s in trace["steps"]] == ["Grasp", "MoveTo", "Rotate"]
    assert {s["trajectory"]["arm"] for s in trace["steps"]} == {"right"}
    grasp = trace["steps"][0]["grounding"]
    left, right = (np.array(k["position_m"]) for k in grasp["keypoints"])
    assert float(np.linalg.norm(left - right)) < 0.006  # across the rim's wall


def test_a_press_moves_the_button_past_its_pressed_depth_with_the_closed_fingertips(
        tmp_path: Path) -> None:
    # The functional suite's button: a 36 mm cap 6 mm above its housing, pressed from 3 mm.
    # The fingertips (not the tool centre, 20 mm behind them) stand off over the cap, close
    # in free air and go 5 mm past its top.
    code, trace = _run(tmp_path, "press the push button", "--scene", "functional_press")
    assert code == 0 and trace["world"]["passed"]
    assert trace["judge"]["predicate"] == "button_pressed"
    press = trace["steps"][0]
    assert press["trajectory"]["gripper_events"] == [
        {"time_s": press["trajectory"]["gripper_events"][0]["time_s"], "arm":
         press["trajectory"]["arm"], "action": "close", "opening_m": 0.0}]
    (post,) = press["post"]
    assert post["value"] and post["evidence"].startswith("the fingertips went ")
    went = float(post["evidence"].split()[3])
    assert 3.0 < went < 6.0  # past the pressed depth, short of the 6 mm stop


def test_a_fold_pins_the_left_half_and_lays_the_right_edge_on_the_centre_line(
        tmp_path: Path) -> None:
    # Fold = Press (pin) -> Grasp -> MoveTo (fold). The left arm pins the far edge of the
    # towel's left half and stays (its fingertips squeeze the 6 mm cloth, 3 mm over the
    # table); the right arm pinches the right edge on its top, carries it up and over, and
    # lays it on the centre line while holding it, the arms side by side.
    code, trace = _run(tmp_path, "fold the towel's edge to the center", "--scene",
                       "functional_fold")
    assert code == 0 and trace["world"]["passed"], trace["world"]
    assert trace["world"]["detail"].startswith("edge_folded passed: ")
    assert "the right edge of 'fold_towel'" in trace["world"]["detail"]
    assert trace["world"]["final"].startswith("edge_folded passed: ")  # and it stays folded
    pin, grasp, fold = trace["steps"]
    assert [(s["skill"], s["meta"]) for s in trace["steps"]] == [
        ("Press", "Fold"), ("Grasp", "Fold"), ("MoveTo", "Fold")]
    assert [s["trajectory"]["arm"] for s in trace["steps"]] == ["left", "right", "right"]
    assert pin["trajectory"]["stages"] == ["pre_press", "press"]  # no release: it stays
    (post,) = pin["post"]
    went = float(post["evidence"].split()[3])
    assert post["value"] and 1.0 <= went < 6.0  # into the cloth, not through it
    assert pin["execution"]["table_force_n"] < TABLE_FORCE_LIMIT
    edge = grasp["grounding"]["keypoints"][0]
    assert edge["label"] == "grasp_left" and edge["position_m"][1] == pytest.approx(-0.108,
                                                                                abs=0.004)
    assert fold["trajectory"]["stages"] == ["fold_over", "fold_down"]
    assert fold["state"]["arms"]["left"]["touches"] == "fold_towel"  # pinned to the end


def test_a_cap_is_grasped_where_it_is_and_unscrewed_a_quarter_turn(tmp_path: Path) -> None:
    # The screw bottle's cap cannot be lifted off: Unscrew grasps it in Grasp's `stay`
    # mode (no lift, no retract) and turns the wrist about the cap's axis.
    code, trace = _run(tmp_path, "unscrew the cap of the screw bottle", "--scene",
                       "functional_unscrew")
    assert code == 0 and trace["world"]["passed"]
    assert trace["judge"]["predicate"] == "cap_turned"
    grasp, turn = trace["steps"]
    assert grasp["trajectory"]["stages"] == ["pre_grasp2", "pre_grasp1", "grasp"]
    assert all(v["value"] for v in grasp["post"] + turn["post"])
    assert set(turn["trajectory"]["stages"]) == {"turn"}
    turned = float(trace["world"]["detail"].rsplit("turned ", 1)[1].split(" deg")[0])
    assert turned >= 90.0


def test_put_down_sets_the_object_back_where_it_was_taken_and_it_is_grasped_again(
        tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick up the red lego, put it down, then place it into "
                                 "the black cup")
    assert code == 0 and trace["world"]["passed"]
    assert [(s["skill"], s["meta"]) for s in trace["steps"]] == [
        ("Grasp", "Pick"), ("MoveTo", "Pick"), ("MoveTo", "PutDown"), ("Release", "PutDown"),
        ("Grasp", "Pick"), ("MoveTo", "Pick"), ("MoveTo", "Place"), ("Release", "Place")]
    # Where the oracle finds the lego when it is taken, and again after it was set down.
    taken, again = (np.array(trace["steps"][i]["grounding"]["held"]["centroid_m"])
                    for i in (0, 4))
    assert float(np.linalg.norm(again - taken)) < 0.003
    # Let go of just above the table: its lowest point within the close class (<= 1.2 cm).
    let_go = np.array(trace["steps"][3]["grounding"]["held"]["centroid_m"])
    assert 0.0 < let_go[2] - taken[2] < 0.012


def test_a_false_precondition_stops_before_anything_moves(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # The planner would take the lego first; with its check bypassed, the runtime's own
    # pre-condition check (from sensors and Φ) is what stops the plan.
    def unchecked(text: str, calls: list[SkillCall], library: SkillLibrary, expand: Any,
                  take: str | None, put_down: str | None) -> CheckedPlan:
        return CheckedPlan(tuple(calls), tuple(expand(calls, 0)), ())

    monkeypatch.setattr("maniskill.plan.planner.check_plan", unchecked)
    code, trace = _run(tmp_path, "put the red lego into the brown box",
                       "--scene", str(SCENES / "run_toy_cone.yaml"))
    assert code == 2
    assert trace["failure"] == {"step": 0, "skill": "MoveTo", "stage": "pre",
                                "evidence": "holding(red_lego) is false: no arm holds "
                                            "'red_lego'"}
    assert trace["steps"][0]["trajectory"] is None  # nothing was compiled, nothing moved


def test_a_step_no_arm_can_compile_fails_at_compile(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick the blue cone and place it into the brown box",
                       "--scene", str(SCENES / "run_toy_cone.yaml"))
    assert code == 2
    assert trace["failure"]["stage"] == "compile" and trace["failure"]["step"] == 0
    assert trace["failure"]["evidence"].startswith("no free arm can do it on blue_cone")


class _FaultySensor(ABC):
    """The oracle with a fault in what it reports of every Grasp (`fault`)."""

    name = "oracle"

    def __init__(self, inner: Grounder) -> None:
        self.inner = inner

    def ground(self, request: GroundingRequest, observation: Observation | None,
               state: object) -> Grounding:
        grounding = self.inner.ground(request, observation, state)  # type: ignore[arg-type]
        step = grounding.step
        if request.atomic.skill != "Grasp" or step.held is None:
            return grounding
        return replace(grounding, step=self.fault(step))

    @abstractmethod
    def fault(self, step: GroundedStep) -> GroundedStep:
        """`step` as the faulty sensor reports it."""


class _GroundedTooHigh(_FaultySensor):
    """It sees the object 6 cm above where it is: the pads pass over its top."""

    def fault(self, step: GroundedStep) -> GroundedStep:
        assert step.held is not None
        up = np.array([0.0, 0.0, 0.06])
        keypoints = tuple(GroundedKeypoint(k.label, k.position + up, k.normal)
                          for k in step.keypoints)
        held = ObjectGeometry(step.held.name, step.held.points + up, step.held.dimensions)
        return replace(step, keypoints=keypoints, held=held)


class _SeenNarrower(_FaultySensor):
    """It sees the object 18 mm narrower across the grasp than it is: the two contacts that
    much closer together and its cloud squeezed to match (their midpoint where it is)."""

    def fault(self, step: GroundedStep) -> GroundedStep:
        left, right = step.keypoint("grasp_left"), step.keypoint("grasp_right")
        assert left is not None and right is not None and step.held is not None
        span = float(np.linalg.norm(right.position - left.position))
        inward = (right.position - left.position) / span
        moved = {"grasp_left": left.position + 0.009 * inward,
                 "grasp_right": right.position - 0.009 * inward}
        keypoints = tuple(GroundedKeypoint(k.label, moved.get(k.label, k.position), k.normal)
                          for k in step.keypoints)
        middle = (left.position + right.position) / 2
        across = (step.held.points - middle) @ inward
        squeezed = step.held.points - np.outer(across * 0.018 / span, inward)
        held = ObjectGeometry(step.held.name, squeezed, step.held.dimensions)
        return replace(step, keypoints=keypoints, held=held)


def _run_with(sensor: type[_FaultySensor], library: SkillLibrary,
              robot_model: RobotModel) -> RunFailure:
    request = RunRequest(DEFAULT, artifacts=Path(os.environ["MSF_TEST_ARTIFACTS"]))
    report = run_instruction(request, library, robot_model, OfflineAgent(), sensing=sensor)
    assert report.failure is not None and not report.succeeded
    return report.failure


def test_fingers_that_stall_wide_of_the_contact_width_abort_the_step(
        library: SkillLibrary, robot_model: RobotModel) -> None:
    failure = _run_with(_SeenNarrower, library, robot_model)
    assert (failure.step, failure.stage) == (0, Stage.EXECUTE)
    assert "fingers stalled at" in failure.evidence
    assert "wider than the contact width 13.0 mm" in failure.evidence


def test_fingers_that_close_on_nothing_abort_the_step(library: SkillLibrary,
                                                      robot_model: RobotModel) -> None:
    failure = _run_with(_GroundedTooHigh, library, robot_model)
    assert (failure.step, failure.stage) == (0, Stage.EXECUTE)
    assert "fingers closed to" in failure.evidence
    assert "nothing between them (contact width 31.7 mm)" in failure.evidence


def test_a_trajectory_the_validator_refuses_fails_at_validate(library: SkillLibrary,
                                                              robot_model: RobotModel) -> None:
    strict = CompileOptions(safety=SafetyOptions(rate_tolerance=-0.5))  # half the limits
    request = RunRequest(DEFAULT, artifacts=Path(os.environ["MSF_TEST_ARTIFACTS"]))
    report = run_instruction(request, library, robot_model, OfflineAgent(), options=strict)
    assert report.failure is not None
    assert (report.failure.step, report.failure.stage) == (0, Stage.VALIDATE)
    assert "unsafe trajectory: velocity check failed" in report.failure.evidence


@pytest.mark.parametrize(("args", "message"), [
    (["pick the green dragon"], "error: no object 'green dragon' in scene 'tabletop'; its "
     "objects: black_cup, blue_bowl, brown_box, penguin, red_lego, yellow_pencil"),
    ([DEFAULT, "--scene", "moon"], "error: unknown scene 'moon'"),
    ([DEFAULT, "--seed", "-1"],
     "Error: Invalid value for '--seed': Input should be greater than or equal to 0"),
])
def test_bad_input_is_exit_1_with_a_clear_message(args: list[str], message: str) -> None:
    result = runner.invoke(app, ["run", *args])
    assert result.exit_code == 1
    assert message in result.output


def test_a_trace_in_a_missing_folder_is_refused_before_running(tmp_path: Path) -> None:
    trace = tmp_path / "nowhere" / "trace.json"
    result = runner.invoke(app, ["run", DEFAULT, "--trace", str(trace)])
    assert result.exit_code == 1
    assert f"error: --trace {trace}: folder '{trace.parent}' does not exist" in result.output
    assert not trace.parent.exists()


def test_an_invalid_cached_artifact_is_refused_unless_refilled(artifacts: Path,
                                                               tmp_path: Path) -> None:
    cache = tmp_path / "filled"
    shutil.copytree(artifacts, cache)
    # The lego's Grasp for the default task, hand-edited into something the schema refuses.
    grasp = next(p for p in (cache / "Grasp").glob("red-lego--*.yaml")
                 if "meta: Pick" in p.read_text() and "ablation: none" in p.read_text())
    grasp.write_text(grasp.read_text().replace("tolerance: precise", "tolerance: exact"))
    edited = grasp.read_text()
    refused = runner.invoke(app, ["run", DEFAULT, "--artifacts", str(cache)])
    assert refused.exit_code == 1
    assert f"{grasp} was not overwritten: fix it, or fill it again with msf fill --refill" \
        in refused.output
    assert grasp.read_text() == edited
    refilled = runner.invoke(app, ["run", DEFAULT, "--artifacts", str(cache), "--refill"])
    assert refilled.exit_code == 0, refilled.output
    assert "tolerance: exact" not in grasp.read_text()
