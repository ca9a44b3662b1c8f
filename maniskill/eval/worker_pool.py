"""Long-lived worker processes that run trials: imports, the library and the robot model are
loaded once per worker, and a worker that dies or hangs is replaced.

Each worker reports the stage its trial has reached as it goes, so that a trial past its
wall-clock limit is recorded as `timeout`, and one whose worker died as `crash`, each with
the last stage reached; the evaluation goes on. The limit is only a hang guard: results do
not depend on it (every planner stops on counts, not on time).
"""

import multiprocessing
import signal
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any, Protocol

from maniskill.eval.eval_trial import Trial
from maniskill.eval.trial_result import TrialResult
from maniskill.eval.trial_runner import RunnerSetup, TrialListener, TrialRunner
from maniskill.exceptions import ManiskillError

#: How long a new worker may take to load the library and the robot [s].
STARTUP_S = 300.0

ResultSink = Callable[[TrialResult], None]


class Runner(Protocol):
    """What a worker runs trials with (`TrialRunner`; tests give faulty ones)."""

    def run(self, trial: Trial, on_stage: TrialListener | None = None) -> TrialResult:
        """The trial's result."""
        ...


RunnerFactory = Callable[[RunnerSetup], Runner]


class WorkerStartError(ManiskillError):
    """A worker that could not start (its error, or no word within STARTUP_S)."""


def _worker_main(factory: RunnerFactory, setup: RunnerSetup, connection: Connection) -> None:
    # Ctrl-C is the driver's to handle: it stops the workers after its last commit.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    runner = factory(setup)
    connection.send(("ready",))
    while True:
        trial = connection.recv()
        if trial is None:
            return
        result = runner.run(trial, lambda i, s, st: connection.send(("stage", i, s, st)))
        connection.send(("result", result))


@dataclass
class _Worker:
    process: BaseProcess
    connection: Connection
    trial: Trial | None = None
    deadline: float = 0.0
    started: float = 0.0
    stage: list[Any] = field(default_factory=lambda: [None, None, "plan"])


class WorkerPool:
    """`workers` processes running `factory(setup)`'s trials, each trial within
    `trial_timeout_s` of wall time (see the module docstring)."""

    def __init__(self, setup: RunnerSetup, workers: int, trial_timeout_s: float,
                 factory: RunnerFactory = TrialRunner) -> None:
        if workers < 1:
            raise ValueError(f"workers must be at least 1, not {workers}")
        self.setup, self.count, self.timeout_s = setup, workers, trial_timeout_s
        self.factory = factory
        self.context = multiprocessing.get_context("spawn")  # no forked MuJoCo or GL state
        self.workers: list[_Worker] = []

    def _start(self) -> _Worker:
        ours, theirs = self.context.Pipe()
        process = self.context.Process(target=_worker_main, daemon=True,
                                       args=(self.factory, self.setup, theirs))
        process.start()
        theirs.close()
        if not ours.poll(STARTUP_S):
            process.kill()
            raise WorkerStartError(f"a worker sent no word within {STARTUP_S:.0f} s of "
                                   "starting")
        try:
            message = ours.recv()
        except EOFError:
            process.join()
            raise WorkerStartError(f"a worker died while starting (exit code "
                                   f"{process.exitcode}); run one trial with msf run to see "
                                   "why") from None
        assert message == ("ready",), message
        return _Worker(process, ours)

    def run(self, trials: Sequence[Trial], on_result: ResultSink) -> None:
        """Runs `trials`, calling `on_result` (in this process) as each one ends, in the
        order they end. Workers are stopped on return and on any exception."""
        pending = deque(trials)
        try:
            while len(self.workers) < min(self.count, len(pending)):
                self.workers.append(self._start())
            while pending or any(w.trial is not None for w in self.workers):
                for worker in self.workers:
                    if worker.trial is None and pending:
                        self._assign(worker, pending.popleft())
                self._collect(on_result)
        finally:
            self.close()

    def _assign(self, worker: _Worker, trial: Trial) -> None:
        now = time.perf_counter()
        worker.trial, worker.started, worker.deadline = trial, now, now + self.timeout_s
        worker.stage = [None, None, "plan"]
        worker.connection.send(trial)

    def _collect(self, on_result: ResultSink) -> None:
        busy = [w for w in self.workers if w.trial is not None]
        left = max(0.0, min(w.deadline for w in busy) - time.perf_counter())
        ready = wait([w.connection for w in busy] + [w.process.sentinel for w in busy], left)
        for worker in busy:
            if worker.connection in ready:
                try:
                    while worker.trial is not None and worker.connection.poll():
                        self._message(worker, worker.connection.recv(), on_result)
                except (EOFError, ConnectionResetError):
                    self._lost(worker, "crash", on_result)
            elif worker.process.sentinel in ready:
                self._lost(worker, "crash", on_result)
            elif time.perf_counter() >= worker.deadline:
                self._lost(worker, "timeout", on_result)

    def _message(self, worker: _Worker, message: tuple[Any, ...], on_result: ResultSink) -> None:
        if message[0] == "stage":
            worker.stage = list(message[1:])
            return
        worker.trial = None
        on_result(message[1])

    def _lost(self, worker: _Worker, stage: str, on_result: ResultSink) -> None:
        """The worker died or hung: its trial is recorded, the worker replaced."""
        trial = worker.trial
        assert trial is not None
        index, skill, reached = worker.stage
        worker.process.kill()
        worker.process.join()
        elapsed = time.perf_counter() - worker.started
        where = f"stage {reached}" + ("" if index is None or index < 0 else
                                      f" of step {index} ({skill})")
        why = (f"past the {self.timeout_s:g} s limit at {where}" if stage == "timeout" else
               f"the worker died (exit code {worker.process.exitcode}) at {where}")
        self.workers[self.workers.index(worker)] = self._start()
        on_result(TrialResult.stopped(trial, stage, why,
                                      step=None if index is None or index < 0 else int(index),
                                      skill=skill or None, wall_s=elapsed))

    def close(self) -> None:
        """Stops every worker (asks, then kills those that do not stop)."""
        for worker in self.workers:
            try:
                if worker.trial is None:
                    worker.connection.send(None)
            except (BrokenPipeError, OSError):
                pass
        for worker in self.workers:
            worker.process.join(timeout=5.0 if worker.trial is None else 0.0)
            if worker.process.is_alive():
                worker.process.kill()
                worker.process.join()
            worker.connection.close()
        self.workers = []
