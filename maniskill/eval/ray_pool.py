"""Trials on an existing Ray cluster (`msf eval --ray auto|ADDRESS`): the worker pool's
contract, with Ray actors for workers.

One actor per CPU of the cluster holds one runner, so that imports, the library and the
robot model are loaded once per actor, as in a local worker. The driver hands each idle actor
its next trial, collects results with `ray.wait` as they end and calls `on_result` itself
(only the driver writes the results database). A trial past its wall-clock limit is recorded
as `timeout` and its actor killed; one whose actor died as `crash`; each with the last stage
reached, which runners report to a small stage-board actor as they go. A lost actor is
replaced and the evaluation goes on.

The cluster's nodes must run the same code (maniskill installed) and see the artifacts
folder at the same path (a shared filesystem), as a local worker does. This is the project's
only `import ray`: the package is the optional `ray` extra.
"""

import contextlib
import re
import socket
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from maniskill.eval.eval_trial import Trial
from maniskill.eval.trial_result import TrialResult
from maniskill.eval.trial_runner import RunnerSetup, TrialRunner
from maniskill.eval.worker_pool import STARTUP_S, ResultSink, RunnerFactory, WorkerStartError
from maniskill.exceptions import ManiskillError

#: How long the cluster's address may take to accept a connection before it is given up [s]
#: (ray.init itself retries an unreachable address for about 14 minutes).
CONNECT_TIMEOUT_S = 5.0

#: The last stage a trial reached, as a local worker reports it: (step index or -1, skill,
#: stage name); (None, None, "plan") before the first report.
Stage = tuple[int | None, str | None, str]
_NO_STAGE: Stage = (None, None, "plan")


class RayUnavailable(ManiskillError):
    """`--ray` without the ray package installed, or no Ray cluster at the address given."""


class _StageBoard:
    """The last stage each running trial reached, by trial key (a Ray actor): kept outside
    the runner's actor so that it survives the actor's death."""

    def __init__(self) -> None:
        self.stages: dict[tuple[Any, ...], Stage] = {}

    def set(self, key: tuple[Any, ...], index: int, skill: str, stage: str) -> None:
        """Records that trial `key` entered `stage`."""
        self.stages[key] = (index, skill, stage)

    def get(self, key: tuple[Any, ...]) -> Stage:
        """The last stage trial `key` reached."""
        return self.stages.get(key, _NO_STAGE)


class _RunnerActor:
    """One long-lived worker (a Ray actor): a runner, and the board it reports stages to."""

    def __init__(self, factory: RunnerFactory, setup: RunnerSetup, board: Any) -> None:
        self.runner = factory(setup)
        self.board = board

    def ready(self) -> bool:
        """True once the runner is loaded (its call returns after `__init__`)."""
        return True

    def run(self, trial: Trial) -> TrialResult:
        """The trial's result; every stage it enters is on the board before it goes on."""
        import ray

        def listen(index: int, skill: str, stage: str) -> None:
            # Waited for, so that a stage reached before a crash is never lost in flight.
            ray.get(self.board.set.remote(trial.key, index, skill, stage))

        return self.runner.run(trial, listen)


@dataclass
class _Busy:
    """An actor's running trial."""

    slot: int
    trial: Trial
    started: float
    deadline: float


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as error:
        raise RayUnavailable(f"--ray needs the ray package ({error}); install it with "
                             "pip install 'maniskillformer[ray]'") from None
    return ray


class RayPool:
    """`factory(setup)`'s trials on the Ray cluster at `address` ("auto": the one this
    machine belongs to), each trial within `trial_timeout_s` of wall time (see the module
    docstring). Raises RayUnavailable here when ray is not installed."""

    def __init__(self, setup: RunnerSetup, address: str, trial_timeout_s: float,
                 factory: RunnerFactory = TrialRunner) -> None:
        self.setup, self.address, self.timeout_s = setup, address, trial_timeout_s
        self.factory = factory
        # Ray's remote API is dynamic (handles and `.remote` calls), hence Any.
        self.ray: Any = _import_ray()
        self.actors: list[Any] = []
        self.board: Any = None
        self.actor_class: Any = None

    def run(self, trials: Sequence[Trial], on_result: ResultSink) -> None:
        """Runs `trials`, calling `on_result` (in this process) as each one ends, in the
        order they end. The actors are stopped and the cluster disconnected on return and on
        any exception.

        Raises:
            RayUnavailable: no cluster answers at the address.
            WorkerStartError: an actor could not load its runner.
        """
        if not trials:
            return
        ours = self._connect()
        try:
            self._run(list(trials), on_result)
        finally:
            self.close()
            if ours:
                self.ray.shutdown()

    def _connect(self) -> bool:
        """Connects to the cluster; True if this call made the connection (and so must end
        it), False if this process was already connected."""
        ray = self.ray
        if ray.is_initialized():
            return False
        _probe(ray, self.address)
        try:
            ray.init(address=self.address, ignore_reinit_error=True, log_to_driver=False,
                     logging_level="warning")
        except (ConnectionError, RuntimeError, ValueError, ray.exceptions.RayError) as error:
            ray.shutdown()  # drops whatever half-made connection it left
            raise RayUnavailable(f"cannot connect to the Ray cluster at {self.address!r}: "
                                 f"{type(error).__name__}: {error}") from None
        return True

    def _run(self, trials: list[Trial], on_result: ResultSink) -> None:
        ray = self.ray
        self.board = ray.remote(num_cpus=0)(_StageBoard).remote()
        self.actor_class = ray.remote(num_cpus=1)(_RunnerActor)  # each holds one CPU
        cpus = int(ray.cluster_resources().get("CPU", 0))
        self.actors = self._start(max(1, min(cpus, len(trials))))
        pending = deque(trials)
        busy: dict[Any, _Busy] = {}  # by the result's object ref
        while pending or busy:
            idle = sorted(set(range(len(self.actors))) - {b.slot for b in busy.values()})
            for slot in idle[:len(pending)]:
                trial = pending.popleft()
                now = time.perf_counter()
                busy[self.actors[slot].run.remote(trial)] = _Busy(slot, trial, now,
                                                                  now + self.timeout_s)
            self._collect(busy, on_result)

    def _start(self, count: int) -> list[Any]:
        """`count` new actors, each with its runner loaded (started together)."""
        actors = [self.actor_class.remote(self.factory, self.setup, self.board)
                  for _ in range(count)]
        try:
            self.ray.get([a.ready.remote() for a in actors], timeout=STARTUP_S)
        except self.ray.exceptions.GetTimeoutError:
            self.actors.extend(actors)  # so that close() kills them
            raise WorkerStartError(
                f"{count} Ray worker(s) did not load their runner within {STARTUP_S:.0f} s "
                f"(does the cluster at {self.address!r} have {count} free CPUs?)") from None
        except self.ray.exceptions.RayError as error:
            self.actors.extend(actors)
            plain = re.sub(r"\x1b\[[0-9;]*m", "", str(error))  # ray colours its tracebacks
            raise WorkerStartError(f"a Ray worker could not load its runner: {plain}") from None
        return actors

    def _collect(self, busy: dict[Any, _Busy], on_result: ResultSink) -> None:
        """Waits for the first trial to end or pass its limit, and records what ended."""
        ray = self.ray
        left = max(0.0, min(b.deadline for b in busy.values()) - time.perf_counter())
        ready, _ = ray.wait(list(busy), num_returns=1, timeout=left)
        for ref in ready:
            job = busy.pop(ref)
            try:
                result = ray.get(ref)
            except ray.exceptions.RayTaskError as error:
                # The runner raised what it does not catch (a bug): the local worker would
                # have died of it, so the actor is replaced too.
                cause = error.cause if error.cause is not None else error
                self._lost(job, "crash", f"the worker raised {type(cause).__name__} ({cause})",
                           on_result)
            except ray.exceptions.RayError as error:
                # Its type only: ray's message names process and actor ids, and a result's
                # evidence must not change from one run of the same trial to the next.
                self._lost(job, "crash", f"the Ray worker died ({type(error).__name__})",
                           on_result)
            else:
                on_result(result)
        now = time.perf_counter()
        for ref, job in list(busy.items()):
            if now >= job.deadline:
                del busy[ref]
                self._lost(job, "timeout", f"past the {self.timeout_s:g} s limit", on_result)

    def _lost(self, job: _Busy, stage: str, why: str, on_result: ResultSink) -> None:
        """The trial's actor died or hung: the trial is recorded, the actor replaced."""
        ray = self.ray
        index, skill, reached = ray.get(self.board.get.remote(job.trial.key))
        ray.kill(self.actors[job.slot], no_restart=True)
        elapsed = time.perf_counter() - job.started
        where = f"stage {reached}" + ("" if index is None or index < 0 else
                                      f" of step {index} ({skill})")
        self.actors[job.slot] = self._start(1)[0]
        on_result(TrialResult.stopped(job.trial, stage, f"{why} at {where}",
                                      step=None if index is None or index < 0 else int(index),
                                      skill=skill or None, wall_s=elapsed))

    def close(self) -> None:
        """Kills every actor of this pool (running trials are abandoned)."""
        for actor in [*self.actors, self.board]:
            if actor is None:
                continue
            with contextlib.suppress(ValueError, self.ray.exceptions.RayError):  # gone already
                self.ray.kill(actor, no_restart=True)
        self.actors, self.board = [], None


def probe_cluster(address: str) -> None:
    """Raises RayUnavailable, before anything is written, where ray is not installed or no
    cluster answers at `address` (see `_probe`)."""
    _probe(_import_ray(), address)


def _probe(ray: Any, address: str) -> None:
    """Raises RayUnavailable where nothing accepts connections at the cluster's address, or
    where `address` would have ray start a cluster of its own."""
    if address.startswith("ray://"):
        host_port = address.removeprefix("ray://")  # a Ray Client address, taken as given
    else:
        try:
            # ray's own reading of the address ("auto": RAY_ADDRESS, then the latest
            # `ray start` on this machine), as ray.init will read it.
            resolved = ray._private.services.canonicalize_bootstrap_address(address)
        except ConnectionError as error:
            raise RayUnavailable(f"no Ray cluster found for --ray {address!r}: {error}; "
                                 "start one with ray start --head") from None
        except (AttributeError, ImportError, ValueError):
            resolved = address  # a ray without that helper, or a bad address: ray.init says
        if resolved is None:  # "local": ray would start a throwaway cluster
            raise RayUnavailable(f"--ray takes 'auto' or a running cluster's address, not "
                                 f"{address!r} (start a cluster with ray start --head)")
        host_port = str(resolved)
    host, _, port = host_port.rpartition(":")
    if not host or not port.isdigit():
        return  # not host:port: ray.init says what is wrong with it
    try:
        with socket.create_connection((host.strip("[]"), int(port)), CONNECT_TIMEOUT_S):
            pass
    except OSError as error:
        raise RayUnavailable(f"no Ray cluster answers at {address!r} ({host_port}: {error}); "
                             "start one with ray start --head, or give its address") from None
