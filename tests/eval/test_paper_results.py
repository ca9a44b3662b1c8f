"""The paper's real-robot results as the suites file records them; bad sections are errors
that name the file and the field."""

from pathlib import Path

import pytest

from maniskill.eval.paper_results import load_paper_results
from maniskill.exceptions import SuiteError


def test_the_shipped_paper_results() -> None:
    paper = load_paper_results()
    assert paper.trials == {"instance_transfer": 17, "functional": 17, "long_horizon": 10}
    assert list(paper.counts["instance_transfer"]) == [
        "bottle_cup", "pen", "cable_towel", "bowl", "toy", "tool", "cone", "lego"]
    assert paper.counts["instance_transfer"]["lego"] == {"full": 12, "a1": 10, "a2": 10}
    assert paper.counts["functional"]["fold"] == {"full": 11, "a1": 6, "a2": 9}
    assert paper.count("long_horizon", "task_c", "a2") == 1
    assert paper.count("long_horizon", "task_c", "a3") is None
    assert paper.survival_steps == ("Pick", "Place", "Pick", "Place", "Pick", "Place", "Grasp",
                                    "MoveTo", "Rotate", "Pick", "Place")
    assert paper.survival["a2"] == (10, 10, 9, 9, 9, 8, 6, 5, 1, 1, 1)


def test_task_c_survival_ends_at_the_papers_task_c_count() -> None:
    paper = load_paper_results()
    assert {m: s[-1] for m, s in paper.survival.items()} == paper.counts["long_horizon"]["task_c"]


_SUITES = """\
trials:
  long_horizon: {per: task, count: 10}
suites:
  long_horizon:
    - {task: task_c, scene: s, instruction: i}
"""
_PAPER = """\
paper:
  long_horizon:
    task_c: {full: 5}
"""
_SURVIVAL = """\
task_c_survival:
  steps: [a, b, c, d, e, f, g, h, i, j, k]
  full: [10, 10, 10, 9, 8, 8, 6, 6, 6, 5, 5]
"""


def test_a_minimal_file(tmp_path: Path) -> None:
    path = tmp_path / "suites.yaml"
    path.write_text(_SUITES + _PAPER + _SURVIVAL)
    paper = load_paper_results(path)
    assert paper.counts == {"long_horizon": {"task_c": {"full": 5}}}
    assert paper.trials == {"long_horizon": 10}
    assert paper.survival == {"full": (10, 10, 10, 9, 8, 8, 6, 6, 6, 5, 5)}


@pytest.mark.parametrize(("paper", "survival", "message"), [
    ("", _SURVIVAL, "expected a mapping 'paper: {suite: {unit: {method: count}}}'"),
    ("paper:\n  functional: {press: {full: 1}}\n", _SURVIVAL,
     "paper.functional: no trial count for this suite (trials.functional); suites counted: "
     "long_horizon"),
    ("paper:\n  long_horizon: [1]\n", _SURVIVAL,
     "paper.long_horizon: expected a mapping {unit: {method: count}}"),
    ("paper:\n  long_horizon: {task_d: {full: 1}}\n", _SURVIVAL,
     "paper.long_horizon.task_d: no such unit in suites.long_horizon; units: task_c"),
    ("paper:\n  long_horizon: {task_c: 5}\n", _SURVIVAL,
     "paper.long_horizon.task_c: expected a mapping {method: count}"),
    ("paper:\n  long_horizon: {task_c: {ours: 5}}\n", _SURVIVAL,
     "paper.long_horizon.task_c.ours: unknown method 'ours'; one of full, a1, a2"),
    ("paper:\n  long_horizon: {task_c: {full: 11}}\n", _SURVIVAL,
     "paper.long_horizon.task_c.full: expected a count of 0 to 10 trials, not 11"),
    ("paper:\n  long_horizon: {task_c: {full: '5'}}\n", _SURVIVAL,
     "paper.long_horizon.task_c.full: expected a count of 0 to 10 trials, not '5'"),
    (_PAPER, "", "task_c_survival: expected a mapping with steps and one list of counts per "
     "method"),
    (_PAPER, "task_c_survival:\n  steps: [a, b]\n",
     "task_c_survival.steps: expected a list of the paper's 11 step names, not ['a', 'b']"),
    (_PAPER, _SURVIVAL + "  a1: [10, 10]\n",
     "task_c_survival.a1: expected 11 counts (one per step), not [10, 10]"),
    (_PAPER, _SURVIVAL + "  a3: [10, 10]\n",
     "task_c_survival.a3: unknown method 'a3'; one of full, a1, a2"),
    (_PAPER, _SURVIVAL + "  a2: [10, 10, 9, 9, 9, 8, 6, 5, 1, 2, 1]\n",
     "task_c_survival.a2[9]: survival rises from 1 to 2 at step 10; a trial that stopped "
     "does not go on"),
    (_PAPER, _SURVIVAL + "  a2: [12, 10, 9, 9, 9, 8, 6, 5, 1, 1, 1]\n",
     "task_c_survival.a2[0]: expected a count of 0 to 10 trials, not 12"),
])
def test_bad_sections_name_the_file_and_the_field(tmp_path: Path, paper: str, survival: str,
                                                  message: str) -> None:
    path = tmp_path / "suites.yaml"
    path.write_text(_SUITES + paper + survival)
    with pytest.raises(SuiteError) as caught:
        load_paper_results(path)
    assert str(caught.value) == f"{path}: {message}"


def test_an_unreadable_file_is_a_suite_error(tmp_path: Path) -> None:
    path = tmp_path / "missing.yaml"
    with pytest.raises(SuiteError) as caught:
        load_paper_results(path)
    assert str(caught.value) == f"{path}: file does not exist"
