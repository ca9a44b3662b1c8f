"""JSON Lines exports: provenance first, trials in key order, read back equal; a bad file
is an error naming the file and the line."""

import json
from pathlib import Path

import pytest

from maniskill.eval.eval_export import ExportFileError, export_folder, export_jsonl, read_jsonl
from maniskill.eval.results_db import ResultsDatabase
from tests.eval.test_eval_report import TASK_C_CALLS, result, small_case

PROVENANCE = {"commit": "abc+dirty", "first_seed": "0", "mujoco": "3.3.0"}


def test_export_then_read_gives_the_same_trials(tmp_path: Path) -> None:
    results = [*small_case(), result("task_c", 0, "a2", step_calls=TASK_C_CALLS,
                                     steps_completed=14, succeeded=False, stage="execute"),
               result("pour", 0, "a1", stage="timeout", wall_s=600.0)]
    path = tmp_path / "out" / "results.jsonl"
    assert export_jsonl(reversed(results), path, PROVENANCE) == 6
    provenance, back = read_jsonl(path)
    assert provenance == PROVENANCE
    assert back == sorted(results, key=lambda r: r.key)
    assert [p.name for p in path.parent.iterdir()] == ["results.jsonl"]


def test_the_file_is_provenance_then_one_sorted_object_a_line(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    export_jsonl([result("pen", 0), result("bowl", 1), result("bowl", 0)], path, PROVENANCE)
    lines = path.read_text().splitlines()
    assert lines[0] == ('{"provenance": {"commit": "abc+dirty", "first_seed": "0", '
                        '"mujoco": "3.3.0"}}')
    trials = [json.loads(line) for line in lines[1:]]
    assert [(t["unit"], t["index"]) for t in trials] == [("bowl", 0), ("bowl", 1), ("pen", 0)]
    assert all(list(t) == sorted(t) for t in trials)
    assert trials[0] == result("bowl", 0).as_dict()
    assert path.read_text().endswith("}\n")


def test_the_same_results_give_the_same_bytes(tmp_path: Path) -> None:
    export_jsonl(small_case(), tmp_path / "a.jsonl", PROVENANCE)
    export_jsonl(list(reversed(small_case())), tmp_path / "b.jsonl", dict(reversed(
        PROVENANCE.items())))
    assert (tmp_path / "a.jsonl").read_bytes() == (tmp_path / "b.jsonl").read_bytes()


def test_export_a_results_folder(tmp_path: Path) -> None:
    folder = tmp_path / "eval"
    database = ResultsDatabase.open(folder, PROVENANCE)
    for r in small_case():
        database.add(r)
    database.close()
    assert export_folder(folder, tmp_path / "results.jsonl") == 4
    assert read_jsonl(tmp_path / "results.jsonl") == (
        PROVENANCE, sorted(small_case(), key=lambda r: r.key))


def _line(**changes: object) -> str:
    return json.dumps({**result("bowl").as_dict(), **changes}, sort_keys=True)


_HEAD = json.dumps({"provenance": PROVENANCE})


@pytest.mark.parametrize(("text", "message"), [
    ("", "empty; expected a provenance line, then one trial a line"),
    (_line() + "\n", 'line 1: expected {"provenance": {name: text, ...}} first, not '
     + _line()[:200]),
    ('{"provenance": {"commit": 1}}\n', 'line 1: expected {"provenance": {name: text, ...}} '
     'first, not {"provenance": {"commit": 1}}'),
    (_HEAD + "\n{not json\n", "line 2: not JSON (Expecting property name enclosed in double "
     "quotes: line 1 column 2 (char 1))"),
    (_HEAD + "\n\n", "line 2: not JSON (Expecting value: line 1 column 1 (char 0))"),
    (_HEAD + "\n[1, 2]\n", "line 2: expected a trial object, not [1, 2]"),
    (_HEAD + '\n{"suite": "x", "colour": 1}\n', "line 2: not a trial: missing unit, index, "
     "method, grounder, noise, seed, task, scene, instruction, succeeded, believed, stage, "
     "step, skill, evidence, steps_completed, step_calls, calls_total, world, tokens, "
     "simulated_s, wall_s; unknown colour"),
    (_HEAD + "\n" + _line(index="0", succeeded=1, step_calls=[0, "1"]) + "\n",
     "line 2: bad values: index '0', succeeded 1, step_calls [0, '1']"),
    (_HEAD + "\n" + _line(wall_s=float("nan")) + "\n", "line 2: not JSON (NaN is not a JSON "
     "number)"),
    (_HEAD + "\n" + _line(stage="lost") + "\n", "line 2: unknown trial stage 'lost'; one of "
     "plan, fill, ground, pre, compile, validate, execute, post, done, timeout, crash"),
    (_HEAD + "\n" + _line() + "\n" + _line(wall_s=3.0) + "\n",
     "line 3: trial ('instance_transfer', 'bowl', 0, 'full', 'oracle', 'none') is already on "
     "line 2"),
])
def test_bad_files_name_the_line(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "results.jsonl"
    path.write_text(text)
    with pytest.raises(ExportFileError) as caught:
        read_jsonl(path)
    assert str(caught.value) == f"{path}: {message}"


def test_an_unreadable_file(tmp_path: Path) -> None:
    with pytest.raises(ExportFileError) as caught:
        read_jsonl(tmp_path / "none.jsonl")
    assert str(caught.value) == f"{tmp_path / 'none.jsonl'}: cannot read: No such file or directory"
    (tmp_path / "latin.jsonl").write_bytes(b'{"provenance": {"a": "\xe9"}}\n')
    with pytest.raises(ExportFileError) as caught:
        read_jsonl(tmp_path / "latin.jsonl")
    assert str(caught.value) == f"{tmp_path / 'latin.jsonl'}: not UTF-8 (byte 22)"
