"""`run_eval` on real trials (MuJoCo physics, the oracle grounder): results committed as
trials end, the same whatever the number of workers, a run stopped after k trials and run
again gives the same database as one never stopped, and a folder made by something else
is refused."""

from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import pytest

from maniskill.eval.eval_run import EvalRequest, EvalStopped, run_eval
from maniskill.eval.results_db import ResultsDatabase, ResultsFolderError
from maniskill.eval.trial_result import MACHINE_FIELDS


def _content(folder: Path) -> list[dict[str, Any]]:
    database = ResultsDatabase.open(folder)
    try:
        rows = [asdict(r) for r in database.results()]
    finally:
        database.close()
    return [{k: v for k, v in row.items() if k not in MACHINE_FIELDS} for row in rows]


@pytest.fixture(scope="module")
def request_(tmp_path_factory: pytest.TempPathFactory, artifacts: Path) -> EvalRequest:
    # Seed 4 gives the red lego (the lego group's first instance) a layout it is carried
    # into the box in, so that the comparison covers a run through every stage as well as
    # failures (found in a whole `msf eval` run: lego trial 4, full and a2).
    return EvalRequest(out=tmp_path_factory.mktemp("eval") / "whole",
                       suites=("instance_transfer", "functional"), methods=("full", "a2"),
                       trials=1, first_seed=4, workers=1, artifacts=artifacts)


@pytest.fixture(scope="module")
def whole(request_: EvalRequest) -> list[dict[str, Any]]:
    results = run_eval(request_)
    assert len(results) == (8 + 4) * 2
    return _content(request_.out)


def test_every_trial_is_stored_once_with_its_seed_and_stage(whole: list[dict[str, Any]]) -> None:
    assert len(whole) == 24 and all(r["seed"] == 4 for r in whole)
    lego = [r for r in whole if r["unit"] == "lego"]
    assert [(r["method"], r["task"], r["succeeded"], r["stage"]) for r in lego] == [
        ("a2", "red_lego", True, "done"), ("full", "red_lego", True, "done")]
    assert lego[0]["steps_completed"] == 4 and lego[0]["calls_total"] == 2
    functional = [r for r in whole if r["suite"] == "functional"]
    # The press (its closed fingertips on the cap) succeeds; what fails says where.
    assert {(r["unit"], r["method"]) for r in functional if r["succeeded"]} >= {
        ("press", "full"), ("press", "a2")}
    assert all(r["stage"] != "done" for r in functional if not r["succeeded"])


def test_stopped_after_k_trials_then_rerun_gives_the_same_database_with_two_workers(
        request_: EvalRequest, whole: list[dict[str, Any]], tmp_path: Path) -> None:
    stopped = replace(request_, out=tmp_path / "resumed", workers=2)
    with pytest.raises(EvalStopped):
        run_eval(stopped, stop_after=5)
    assert len(_content(stopped.out)) == 5  # committed before the stop, nothing more
    seen: list[tuple[int, int]] = []
    run_eval(stopped, lambda state, result: seen.append((state.skipped, state.finished)))
    assert seen[0] == (5, 5) and seen[-1] == (5, 24)  # the five were skipped, not rerun
    assert _content(stopped.out) == whole


def test_a_folder_made_by_something_else_is_refused_and_left_as_it_was(
        request_: EvalRequest, whole: list[dict[str, Any]]) -> None:
    other_seed = replace(request_, first_seed=5)
    with pytest.raises(ResultsFolderError) as caught:
        run_eval(other_seed)
    assert str(caught.value) == (
        f"{request_.out / 'results.sqlite'}: made by something else, refusing to mix "
        "results (first_seed: '4' here, '5' now); use another --out")
    assert _content(request_.out) == whole


def test_a_folder_of_other_files_is_not_a_results_folder(
        request_: EvalRequest, tmp_path: Path) -> None:
    (tmp_path / "notes.txt").write_text("mine\n")
    with pytest.raises(ResultsFolderError) as caught:
        run_eval(replace(request_, out=tmp_path))
    assert str(caught.value) == (f"{tmp_path}: not a results folder (it holds other files "
                                 "and no results.sqlite); choose an empty or new folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


def test_artifacts_missing_are_filled_first_so_that_a_rerun_is_not_refused(
        artifacts: Path, tmp_path: Path) -> None:
    import shutil

    mine = tmp_path / "filled"
    shutil.copytree(artifacts, mine)
    removed = sorted((mine / "Press").glob("push-button--*.yaml"))
    for path in removed:
        path.unlink()
    request = EvalRequest(out=tmp_path / "out", suites=("functional",), methods=("full",),
                          trials=1, workers=1, artifacts=mine)
    first = run_eval(request)
    assert sorted((mine / "Press").glob("push-button--*.yaml")) != []
    seen: list[int] = []
    again = run_eval(request, lambda state, result: seen.append(state.skipped))
    assert seen == [4] and again == first  # all four skipped, nothing refused or rerun
