"""The Ray pool on a real local Ray cluster: the same results as local workers, a dead
actor's trial recorded as a crash and a hung one as a timeout, and a clear error, at once,
where there is no cluster or no ray."""

import contextlib
import ctypes
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from maniskill.eval.eval_trial import Trial, plan_trials
from maniskill.eval.ray_pool import CONNECT_TIMEOUT_S, RayPool, RayUnavailable
from maniskill.eval.suite_tasks import load_suite_tasks, load_suite_trials
from maniskill.eval.trial_result import MACHINE_FIELDS, TrialResult
from maniskill.eval.trial_runner import RunnerSetup
from maniskill.eval.worker_pool import WorkerPool
from tests.eval.faulty_runners import FaultyRunner

ROOT = Path(__file__).resolve().parents[2]
RAY = Path(sys.executable).parent / "ray"
#: How long `ray start --head` may take to say it is up [s] (about 3 s here).
HEAD_START_S = 60.0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _start_times() -> dict[int, tuple[int, str]]:
    """Every process's parent and start time, by id (read from /proc; none without it)."""
    out: dict[int, tuple[int, str]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            out[int(stat.parent.name)] = (int(fields[1]), fields[19])
        except (OSError, IndexError, ValueError):
            continue  # gone meanwhile
    return out


def _descendants(pid: int) -> dict[int, str]:
    """Every process below `pid`, with its start time."""
    processes = _start_times()
    out: dict[int, str] = {}
    todo = [pid]
    while todo:
        parent = todo.pop()
        for child, (its_parent, started) in processes.items():
            if its_parent == parent:
                out[child] = started
                todo.append(child)
    return out


def _stop(head: subprocess.Popen[bytes]) -> None:
    """Stops the head: `ray start --block` stops its cluster on SIGTERM; whatever is left
    of it (its process group, and its descendants, by id and start time) is killed."""
    below = _descendants(head.pid)
    head.send_signal(signal.SIGTERM)
    with contextlib.suppress(subprocess.TimeoutExpired):
        head.wait(timeout=30)
    if head.poll() is None:
        os.killpg(head.pid, signal.SIGKILL)
        head.wait()
    now = _start_times()
    for pid, started in below.items():
        if pid in now and now[pid][1] == started:  # the same process still: ours
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def _die_with_pytest() -> None:
    """Run in the head's process before `ray start`: SIGTERM to it when pytest dies, even of
    SIGKILL, so that no cluster outlives the tests (Linux's PR_SET_PDEATHSIG)."""
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)


@pytest.fixture(scope="module")
def ray_head() -> Iterator[str]:
    """A Ray head of 2 CPUs on this machine, for this module; its address."""
    # Unix socket paths under the temp dir must stay under ~100 characters.
    temp = Path(tempfile.mkdtemp(prefix="msf-ray-", dir="/tmp"))
    port = _free_port()
    log = temp / "head.log"
    with pytest.MonkeyPatch.context() as patch:
        # Ray's token authentication, on by default: the head and this driver share a token.
        patch.setenv("RAY_AUTH_TOKEN", secrets.token_hex(32))
        patch.delenv("RAY_ADDRESS", raising=False)
        with log.open("wb") as out:
            head = subprocess.Popen(
                [str(RAY), "start", "--head", f"--port={port}", f"--temp-dir={temp}",
                 "--num-cpus=2", "--include-dashboard=false", "--disable-usage-stats",
                 "--block"], stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
                preexec_fn=_die_with_pytest if sys.platform == "linux" else None)
        try:
            deadline = time.monotonic() + HEAD_START_S
            while b"Ray runtime started" not in log.read_bytes():
                if head.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"ray start --head did not start (exit code "
                                       f"{head.poll()}):\n{log.read_text()}")
                time.sleep(0.1)
            yield f"127.0.0.1:{port}"
        finally:
            _stop(head)
            shutil.rmtree(temp, ignore_errors=True)


def _trials(methods: list[str]) -> tuple[Trial, ...]:
    return plan_trials(load_suite_tasks(), load_suite_trials(), ["functional"], methods,
                       trials=1)


def _artifacts(tmp_path: Path, name: str) -> Path:
    """A fresh copy of the shipped artifacts (each pool fills its own cache misses)."""
    copy = tmp_path / name / "filled"
    shutil.copytree(ROOT / "skills" / "filled", copy)
    return copy


def _comparable(results: list[TrialResult]) -> list[dict[str, Any]]:
    rows = [{k: v for k, v in r.as_dict().items() if k not in MACHINE_FIELDS}
            for r in results]
    return sorted(rows, key=lambda row: (row["unit"], row["index"], row["method"]))


def test_ray_gives_the_same_results_as_local_workers(ray_head: str, tmp_path: Path) -> None:
    import ray

    trials = _trials(["full", "a2"])
    on_ray: list[TrialResult] = []
    RayPool(RunnerSetup(_artifacts(tmp_path, "ray")), ray_head, 600).run(trials, on_ray.append)
    assert not ray.is_initialized()  # disconnected on return
    local: list[TrialResult] = []
    WorkerPool(RunnerSetup(_artifacts(tmp_path, "local")), 1, 600).run(trials, local.append)
    assert len(on_ray) == len(trials)
    assert _comparable(on_ray) == _comparable(local)


def test_a_dead_actor_is_a_crash_a_hung_trial_a_timeout_and_the_rest_still_run(
        ray_head: str, tmp_path: Path) -> None:
    trials = _trials(["full"])
    results: list[TrialResult] = []
    pool = RayPool(RunnerSetup(tmp_path), ray_head, trial_timeout_s=1.5, factory=FaultyRunner)
    pool.run(trials, results.append)
    by_unit = {r.unit: r for r in results}
    assert sorted(by_unit) == sorted(t.unit for t in trials)
    press, pour = by_unit["press"], by_unit["pour"]
    assert (press.stage, press.step, press.skill) == ("crash", 0, "Press")
    assert press.evidence == ("the Ray worker died (ActorDiedError) at stage ground of step 0 "
                              "(Press)")
    assert (pour.stage, pour.step, pour.skill) == ("timeout", 1, "MoveTo")
    assert pour.evidence == "past the 1.5 s limit at stage execute of step 1 (MoveTo)"
    assert pour.wall_s >= 1.5
    assert {by_unit[u].stage for u in ("unscrew", "fold")} == {"compile"}
    assert pool.actors == []  # stopped on return


@pytest.mark.parametrize("address", ["unused port", "local"])
def test_no_cluster_at_the_address_is_ray_unavailable_at_once(address: str,
                                                              tmp_path: Path) -> None:
    import ray

    if address == "unused port":
        address = f"127.0.0.1:{_free_port()}"
    started = time.perf_counter()
    with pytest.raises(RayUnavailable, match=address):
        RayPool(RunnerSetup(tmp_path), address, 600).run(_trials(["full"]), lambda r: None)
    assert time.perf_counter() - started < CONNECT_TIMEOUT_S
    assert not ray.is_initialized()  # and no cluster of its own was started


def test_without_the_ray_package_it_says_how_to_install_it(
        monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    with pytest.raises(RayUnavailable, match=r"pip install 'maniskillformer\[ray\]'"):
        RayPool(RunnerSetup(tmp_path), "auto", 600)
