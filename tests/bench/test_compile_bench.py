"""`bench/compile_bench` and `bench/compile_trial`: suite tasks on seeded layouts, a failed
step counted as a miss, the steps before its contact run timed, the rest not reached, and
the nearest-rank percentiles that read "missed" (the compile times themselves are
measured by `msf bench compile`, never asserted)."""

import math
from collections.abc import Sequence
from functools import cache

import pytest

from maniskill.bench import compile_trial
from maniskill.bench.compile_bench import percentile, run_compile_bench, select_tasks
from maniskill.bench.compile_trial import (
    MISSED,
    TaskTrial,
    TrialSetup,
    failure_causes,
    normalised,
    run_trial,
)
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import CompiledProgram, ProgramCompiler, StepFailed
from maniskill.compile.world_state import WorldState
from maniskill.exceptions import SuiteError
from maniskill.execute.object_names import SceneObjects
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.perception import keypoint_reference
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.plan.planner import Planner
from maniskill.robot.robot_model import RobotModel, load_robot_model
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

TASK_C = ["Grasp", "MoveTo", "MoveTo", "Release"] * 3 + ["Grasp", "MoveTo", "Rotate"] + [
    "Grasp", "MoveTo", "MoveTo", "Release"]


@cache
def _model() -> RobotModel:
    return load_robot_model()


def _trial(library: SkillLibrary, name: str, seed: int) -> TaskTrial:
    (task,) = select_tasks(tasks=[name])
    objects = load_object_library()
    spec = load_scene_spec(find_scene(task.scene), objects)
    model = _model()
    grounder = OracleGrounder(build_scene(spec, seed, objects),
                              model.spec.workspace.table_height,
                              model.spec.gripper("left").max_opening)
    names = SceneObjects(spec.name, {p.id: objects.get(p.object) for p in spec.objects})
    return run_trial(TrialSetup(library, model, Planner(library), OfflineAgent()), task, seed,
                     grounder, names)


def test_percentiles_are_nearest_rank_and_read_missed_past_the_share() -> None:
    assert percentile([], 50) is None
    assert percentile([0.004, 0.001, 0.003, 0.002], 50, 1000.0) == 2.0  # the 2nd of 4
    assert percentile([0.001, 0.002, MISSED, MISSED], 50, 1000.0) == 2.0  # half missed
    assert percentile([0.001, MISSED, MISSED], 50, 1000.0) == "missed"  # more than half
    one = [0.01] * 99 + [MISSED]
    assert percentile(one, 99, 1000.0) == 10.0  # 1 % missed
    assert percentile([*one[1:], MISSED], 99, 1000.0) == "missed"  # 2 %
    assert percentile([1.25, 0.5, 2.0], 100) == 2.0


def test_failures_count_with_numbers_as_n_and_each_arm_by_its_last_try() -> None:
    failure = ("step 0 (Grasp) failed: no free arm can do it on red_lego and the steps that "
               "keep that object; left: step 0 (Grasp): collision risk in step 0: "
               "left_gripper_link is 3.6 mm from penguin (margin 5.0 mm); then step 0 "
               "(Grasp): IK failed (not_converged) for the left arm at tcp (0.3, -0.2, 0.8) "
               "m; right: with the left arm parked, step 2 (MoveTo): unsafe trajectory: "
               "self_collision check failed at t = 1.5 s")
    assert normalised("tcp (0.3069, -0.2028, 0.9030) m after 9 start(s)") == \
        "tcp (N, N, N) m after N start(s)"
    assert failure_causes(failure) == ["IK failed (not_converged)", "unsafe trajectory"]
    assert failure_causes("step 3: cannot ground keypoint grasp_right: the grasp spans "
                          "90.3 mm") == ["cannot ground keypoint grasp_right"]
    assert failure_causes("step 4 (MoveTo) failed: unsafe trajectory: joint limit") == \
        ["unsafe trajectory"]


def test_an_unknown_suite_or_task_lists_the_known_ones() -> None:
    with pytest.raises(SuiteError) as error:
        select_tasks(["functonal"])
    assert str(error.value) == ("unknown suite 'functonal'; known: instance_transfer, "
                                "functional, long_horizon")
    with pytest.raises(SuiteError) as error:
        select_tasks(["functional"], ["pick"])
    assert str(error.value) == "unknown task 'pick'; known: unscrew, pour, press, fold"
    assert [t.task for t in select_tasks(["long_horizon"])] == \
        ["six_objects", "stack_cones", "task_c"]


def test_a_task_that_cannot_be_grounded_misses_its_first_step(
        library: SkillLibrary, monkeypatch: pytest.MonkeyPatch) -> None:
    # A pinch of the towel asked to gather more cloth than half the towel: its edge lies
    # nearer its centre than that, so its first step cannot be grounded.
    monkeypatch.setattr(keypoint_reference, "GATHER_M", 1.0)
    trial = _trial(library, "blue_towel", 2)
    assert not trial.compiled
    assert trial.times == (("Grasp", MISSED),)
    assert trial.not_reached == ("MoveTo", "MoveTo", "Release")
    assert trial.failed_step == 0 and trial.steps == () and trial.seconds == 0.0
    assert trial.failure == ("step 0: cannot ground keypoint grasp_right: no point of "
                             "'blue_towel' is farther in than the reference: it lies 105 mm "
                             "from the part's centre")


def test_the_steps_before_a_failed_run_are_timed_and_the_rest_not_reached(
        library: SkillLibrary) -> None:
    # The torso moves first (timed as Park); the three bricks go in, the cup's grasp for the
    # pour fails.
    trial = _trial(library, "task_c", 0)
    assert (trial.atomic_steps, trial.failed_step, trial.compiled) == (19, 12, False)
    assert [s for s, _ in trial.times] == ["Park", *TASK_C[:13]]
    assert [math.isinf(t) for _, t in trial.times] == [False] * 13 + [True]
    assert [s.step.index for s in trial.steps] == [0, *range(12)]
    assert trial.not_reached == tuple(TASK_C[13:])
    assert trial.failure is not None
    assert trial.failure.startswith("step 12 (Grasp) failed: no free arm can do it on "
                                    "black_cup and the steps that keep that object; ")


def test_a_failure_inside_a_run_misses_the_run_up_to_it(
        library: SkillLibrary, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[int] = []

    class FailsAtTheSecondMove(ProgramCompiler):
        def compile(self, steps: Sequence[GroundedStep],
                    world: WorldState | None = None) -> CompiledProgram:
            calls.append(len(steps))
            raise StepFailed(2, "MoveTo", "unsafe trajectory: torso")

    monkeypatch.setattr(compile_trial, "ProgramCompiler", FailsAtTheSecondMove)
    trial = _trial(library, "red_lego", 0)
    # Grasp ... Release is one run: nothing before it to time, so one compile only.
    assert calls == [4]
    assert trial.times == (("Grasp", MISSED), ("MoveTo", MISSED), ("MoveTo", MISSED))
    assert trial.not_reached == ("Release",)
    assert trial.failure == "step 2 (MoveTo) failed: unsafe trajectory: torso"


def test_the_bench_counts_tasks_steps_and_targets(library: SkillLibrary) -> None:
    result = run_compile_bench(library, _model(), 1, ["instance_transfer"],
                               ["red_lego", "red_bowl"])
    assert result.suites == ["instance_transfer"]
    assert [(r.name, r.tried, r.compiled) for r in result.per_task] == [
        ("instance_transfer/red_bowl", 1, 0), ("instance_transfer/red_lego", 1, 1)]
    assert (result.total.tried, result.total.compiled, result.total.rate) == (2, 1, 0.5)
    rows = {s.skill: (s.attempted, s.compiled, s.missed, s.not_reached) for s in result.skills}
    # Layout seed 0: the lego's four steps compile; the bowl's wall pinch does not (the
    # left arm's retract takes the bowl within the margin of the box, the right arm does
    # not reach it), and its carry and release are never reached.
    assert rows == {"Grasp": (2, 1, 1, 0), "MoveTo": (2, 2, 0, 2), "Release": (1, 1, 0, 1)}
    grasp = next(s for s in result.skills if s.skill == "Grasp")
    assert isinstance(grasp.p50_ms, float) and isinstance(grasp.p99_ms, str)
    # One of five attempted steps missed: p50 is a compiled one, p99 the miss.
    assert isinstance(result.p50_ms, float) and result.p99_ms == "missed"
    (reason,) = result.failures
    assert reason.startswith("step N (Grasp) failed: no free arm can do it on red_bowl and "
                             "the steps that keep that object; left: step N (Grasp): "
                             "collision risk in step N: red_bowl is N mm from brown_box")
    assert result.failures == {reason: 1}
    assert result.causes == {"collision risk": 1, "IK failed (not_converged)": 1}
    assert result.task_c is None
    assert result.targets["p99_ms"] == {"target": 150.0, "measured": "missed", "met": False}
    assert result.targets["task_c_s"] == {"target": 1.5, "measured": None, "met": None}
    assert result.toppra_duration_s > 0.0
    assert set(result.breakdown_ms) == {"joint_path_ik", "timing_toppra", "validation"}


def test_task_c_counts_a_failed_layout_as_a_miss(library: SkillLibrary) -> None:
    result = run_compile_bench(library, _model(), 2, ["long_horizon"], ["task_c"])
    task_c = result.task_c
    assert task_c is not None
    assert (task_c.atomic_steps, task_c.compiled) == (19, [False, False])
    assert (task_c.p50_s, task_c.max_s) == ("missed", "missed")
    assert [f.split(":")[0] for f in task_c.failures] == ["seed 0", "seed 1"]
    assert result.targets["task_c_s"] == {"target": 1.5, "measured": "missed", "met": False}
    assert [(r.name, r.tried, r.compiled) for r in result.per_suite] == [("long_horizon", 2, 0)]

