"""The reach survey: the shipped map is what the compiler's IK finds today."""

import numpy as np
import pytest

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.reach_survey import (
    SURVEY_GRID,
    SURVEY_SETTINGS,
    main,
    posture_q,
    survey_node,
)
from maniskill.robot import load_robot_model
from maniskill.sim.reach_map import REACH_KINDS, default_reach_map


def test_a_sample_of_nodes_solves_as_the_shipped_map_says() -> None:
    model, reach = load_robot_model(), default_reach_map()
    assert reach.grid == SURVEY_GRID and reach.settings == SURVEY_SETTINGS
    rng = np.random.default_rng(5)
    checked = 0
    for posture in reach.postures:
        for arm in reach.arms:
            ik = ArmIK(model, arm, IKOptions(restarts=SURVEY_SETTINGS.restarts))
            q = posture_q(model, posture)
            for kind in REACH_KINDS:
                i, j = int(rng.integers(SURVEY_GRID.nx)), int(rng.integers(SURVEY_GRID.ny))
                found = survey_node(model, ik, q, kind, SURVEY_GRID.node(i, j), SURVEY_SETTINGS)
                assert found == reach.counts[(posture, arm, kind)][i, j], (posture, arm, kind,
                                                                           i, j)
                checked += 1
    assert checked == 30  # 5 postures, 2 arms, 3 kinds


def test_check_passes_on_the_shipped_files(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--check"]) == 0
    assert capsys.readouterr().out == "reach map up to date\n"


def test_an_unknown_option_is_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stopped:
        main(["--bogus"])
    assert stopped.value.code == 1
    assert capsys.readouterr().err.endswith(
        "python -m maniskill.compile.reach_survey: error: unrecognized arguments: --bogus\n")
