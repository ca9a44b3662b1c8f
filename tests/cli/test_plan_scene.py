"""`msf plan --scene`: a scene's objects say what "all the legos" and "both cones" are."""

import json

from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()


def test_all_the_legos_of_a_scene_each_get_their_pick_and_place() -> None:
    result = runner.invoke(app, ["plan", "put all the legos into the brown box", "--scene",
                                 "pick_place_lego", "--json"])
    assert result.exit_code == 0, result.output
    calls = [(c["skill"], c["held"]) for c in json.loads(result.stdout)["calls"]]
    assert calls == [(skill, lego) for lego in ("blue_lego", "lego_tower", "red_lego",
                                                "yellow_lego") for skill in ("Pick", "Place")]


def test_both_cones_of_a_scene_with_three_is_refused() -> None:
    result = runner.invoke(app, ["plan", "stack both cones onto the box", "--scene",
                                 "pick_place_cone"])
    assert result.exit_code == 1
    assert ("error: column 7: 'both cones' needs 2 objects that fit 'cones'; the scene has 3: "
            "blue_cone, orange_cone, yellow_cone") in result.output
