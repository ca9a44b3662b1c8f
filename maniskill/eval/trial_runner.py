"""Runs one trial: `msf run`'s session on the trial's scene, seed and method, as a result.

A runner loads the skill library, the robot model and the agent once and runs any number of
trials with them (a worker process keeps one). Nothing carries over between trials: each
builds its scene from its seed, and the compiler and planners are seeded per trial.
"""

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.eval.eval_trial import Trial
from maniskill.eval.trial_result import TrialResult, result_of_run
from maniskill.exceptions import FillError, ManiskillError, PlanError

#: Called as the trial's run enters a stage: (step index or -1, skill, stage name).
TrialListener = Callable[[int, str, str], None]

#: A method's run ablation (the fill's, or the grounder's for a1).
ABLATION_OF_METHOD = {"full": "none", "a1": "a1", "a2": "a2"}


@dataclass(frozen=True)
class RunnerSetup:
    """What every trial of an evaluation shares: where artifacts are cached and the skill
    library's sources (None: the shipped library)."""

    artifacts: Path
    library_sources: tuple[Path, ...] | None = None


class TrialRunner:
    """Runs trials (see the module docstring)."""

    def __init__(self, setup: RunnerSetup) -> None:
        from maniskill.dsl.library_compiler import default_sources
        from maniskill.dsl.loader import load_library
        from maniskill.fill.offline_agent import OfflineAgent
        from maniskill.robot.robot_model import load_robot_model

        self.setup = setup
        sources = list(setup.library_sources or ()) or default_sources()
        self.library = load_library(sources).library
        self.model = load_robot_model()
        self.agent = OfflineAgent()

    def run(self, trial: Trial, on_stage: TrialListener | None = None) -> TrialResult:
        """The trial's result. Bad input the planner or the agent refuses ends it at plan or
        fill; any other error is a `crash` at the last stage reached, with its message."""
        from maniskill.execute.object_names import ObjectNameError
        from maniskill.execute.run_session import RunRequest, run_instruction

        last: dict[str, Any] = {"index": -1, "skill": "", "stage": "plan"}

        def listen(index: int, skill: str, stage: object) -> None:
            last.update(index=index, skill=skill, stage=str(stage))
            if on_stage is not None:
                on_stage(index, skill, str(stage))

        request = RunRequest(trial.instruction, trial.scene, trial.seed, trial.grounder,
                             ablation=ABLATION_OF_METHOD[trial.method],
                             artifacts=self.setup.artifacts)
        started = time.perf_counter()
        try:
            report = run_instruction(request, self.library, self.model, self.agent, listen)
        except (PlanError, ObjectNameError) as error:
            return TrialResult.stopped(trial, "plan", str(error),
                                       wall_s=time.perf_counter() - started)
        except FillError as error:
            return TrialResult.stopped(trial, "fill", str(error),
                                       wall_s=time.perf_counter() - started)
        except (ManiskillError, ArithmeticError, LookupError, ValueError, RuntimeError) as error:
            index = int(last["index"])
            return TrialResult.stopped(
                trial, "crash", f"{type(error).__name__} at stage {last['stage']}: {error}",
                step=None if index < 0 else index, skill=str(last["skill"]) or None,
                wall_s=time.perf_counter() - started)
        return result_of_run(trial, report)
