"""One `msf run`: the scene built for a seed, the MuJoCo backend on it, the oracle grounder,
the runtime, the judge that watches the world every control period, and an optional video.

The judge's `SuccessProgress` advances after every control period (a button springs back;
a sequence's first goal is later undone by design) and its latched result is reported
beside the run's own post-conditions; runs that believed they succeeded while the world
says no are reported as such.
"""

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.backends.mujoco.mujoco_backend import MujocoBackend
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.execute.object_names import SceneObjects
from maniskill.execute.run_failure import RunFailure, Stage
from maniskill.execute.runtime import RunOptions, RunOutcome, Runtime, StageListener
from maniskill.execute.task_request import TaskRequest
from maniskill.fill.agent import Agent
from maniskill.library import SkillLibrary
from maniskill.perception.grounder import Grounder
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.robot.robot_model import RobotModel
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec
from maniskill.sim.success.sequence_predicate import SuccessProgress
from maniskill.sim.success.success_result import SuccessResult

#: The world settles this long [s] before the first observation and after the last step.
SETTLE = 0.5


@dataclass(frozen=True)
class RunRequest(TaskRequest):
    """What `msf run` was asked: a `TaskRequest`, the backend, where to record a video,
    whether to show MuJoCo's viewer, and whether to fill every step again."""

    backend: str = "mujoco"
    record: Path | None = None
    viewer: bool = False
    refill: bool = False


@dataclass(frozen=True, eq=False)
class RunReport:
    """A finished run: the outcome, the world's verdict (None: nothing judges it), the
    simulated and wall seconds, and the predicate as the world ends (`final`; None: a
    sequence, or nothing judges it). The verdict latches when the predicate first holds,
    so the two can differ: beads still falling when 8 of 10 were in, one bounced out."""

    request: RunRequest
    outcome: RunOutcome
    world: SuccessResult | None
    simulated_s: float
    wall_s: float
    final: SuccessResult | None = None

    @property
    def believed(self) -> bool:
        """Every step's pre- and post-conditions held."""
        return self.outcome.failure is None

    @property
    def succeeded(self) -> bool:
        """The world says the task was done (without a judge: the run believed it)."""
        return self.believed if self.world is None else self.world.passed

    @property
    def failure(self) -> RunFailure | None:
        """The step's failure, if any."""
        return self.outcome.failure

    def as_dict(self) -> dict[str, Any]:
        """The trace: the request, the plan, every step, the verdicts."""
        request, outcome = self.request, self.outcome
        world = None if self.world is None else {
            "passed": self.world.passed, "detail": str(self.world),
            "final": None if self.final is None else str(self.final)}
        return {
            "instruction": request.instruction, "scene": request.scene, "seed": request.seed,
            "grounder": request.grounder, "backend": request.backend,
            "agent": request.agent_name, "ablation": request.ablation,
            "calls": [c.as_dict() for c in outcome.program.calls],
            "objects": outcome.names, "judge": outcome.judge.as_dict(),
            "torso": outcome.torso, "steps": [s.as_dict() for s in outcome.steps],
            "failure": None if outcome.failure is None else outcome.failure.as_dict(),
            "believed_success": self.believed, "world": world, "succeeded": self.succeeded,
            "believed_but_failed": self.believed and not self.succeeded,
            "simulated_s": round(self.simulated_s, 3), "wall_s": round(self.wall_s, 3),
            "real_time_factor": round(self.simulated_s / max(self.wall_s, 1e-9), 3),
            "record": None if request.record is None else str(request.record),
            "viewer": request.viewer,
        }


def run_instruction(request: RunRequest, library: SkillLibrary, model: RobotModel,
                    agent: Agent, on_stage: StageListener | None = None,
                    options: CompileOptions | None = None,
                    sensing: Callable[[Grounder], Grounder] | None = None) -> RunReport:
    """Builds the scene and runs `request.instruction` in it; `options` are the compiler's,
    `sensing` may wrap the grounder (a test's faulty sensor).

    Raises:
        UnknownSceneError, SceneFileError: the scene cannot be found or built.
        PlanError, ObjectNameError, FillError: bad input (nothing moved).
        UnimplementedPredicate: the library declares a predicate the runtime lacks.
    """
    from maniskill.backends.mujoco.live_viewer import LiveViewer
    from maniskill.backends.mujoco.video_recorder import VideoRecorder

    started = time.perf_counter()
    objects_library = load_object_library()
    spec = load_scene_spec(find_scene(request.scene), objects_library)
    scene = build_scene(spec, request.seed, objects_library)
    objects = SceneObjects(spec.name, {p.id: objects_library.get(p.object)
                                       for p in spec.objects})
    backend = MujocoBackend(scene, model)
    grounder: Grounder = OracleGrounder(scene, model.spec.workspace.table_height,
                                        model.spec.gripper("left").max_opening)
    if sensing is not None:
        grounder = sensing(grounder)
    run_options = RunOptions(seed=request.seed, ablation=request.ablation,
                             artifacts=request.artifacts, compile=options or CompileOptions(),
                             refill=request.refill)
    runtime = Runtime(library, model, backend, grounder, agent, spec, objects, run_options,
                      on_stage)
    if on_stage is not None:
        on_stage(-1, "", Stage.PLAN)
    program, names, judge = runtime.prepare(request.instruction)
    if on_stage is not None:
        on_stage(-1, "", Stage.FILL)
    fills = runtime.fill(program)
    progress = None if judge.predicate is None else SuccessProgress.start(judge.predicate)

    def watch() -> None:
        nonlocal progress
        if progress is not None:
            progress = progress.advance(scene)

    recorder = None if request.record is None else VideoRecorder(scene, request.record)
    viewer = LiveViewer(scene) if request.viewer else None
    backend.observers.append(watch)
    if recorder is not None:
        backend.observers.append(recorder)
    if viewer is not None:
        backend.observers.append(viewer)
    kept = False
    try:
        backend.settle(SETTLE)
        outcome = runtime.run(program, names, judge, fills)
        backend.settle(SETTLE)
        kept = True
    finally:
        if recorder is not None:
            recorder.close(keep=kept)
        if viewer is not None:
            viewer.close()
    final = (progress.steps[0].evaluate(scene)
             if progress is not None and len(progress.steps) == 1 else None)
    world = None if progress is None else _verdict(progress, final)
    return RunReport(request, outcome, world, backend.time, time.perf_counter() - started,
                     final)


def _verdict(progress: SuccessProgress, final: SuccessResult | None) -> SuccessResult:
    """A one-step progress reports its own predicate's verdict (latched when it held, else
    `final`, as it is now); a sequence, how many of its steps were reached in order."""
    if final is not None:
        return progress.results[0] if progress.results else final
    return progress.result()
