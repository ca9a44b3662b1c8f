"""Trial runners for the worker pool's tests: fast, without physics, and with the faults a
real run can have (a worker that dies, a trial that hangs). Module level, so that spawned
workers can import them."""

import os
import time

from maniskill.eval.eval_trial import Trial
from maniskill.eval.trial_result import TrialResult
from maniskill.eval.trial_runner import RunnerSetup, TrialListener


class FaultyRunner:
    """Every trial fails at compile, except: unit `press` kills its worker after reaching
    step 0's ground stage, unit `pour` hangs in step 1's execute stage."""

    def __init__(self, setup: RunnerSetup) -> None:
        self.setup = setup

    def run(self, trial: Trial, on_stage: TrialListener | None = None) -> TrialResult:
        listen = on_stage or (lambda index, skill, stage: None)
        if trial.unit == "press":
            listen(0, "Press", "ground")
            os._exit(3)
        if trial.unit == "pour":
            listen(1, "MoveTo", "execute")
            time.sleep(3600)
        listen(0, "Grasp", "compile")
        return TrialResult.stopped(trial, "compile", f"fake failure of {trial.label}",
                                   step=0, skill="Grasp")
