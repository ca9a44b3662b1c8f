"""`msf run` moves the torso to the program's posture before step 0, and again between calls
where the next one needs it, in MuJoCo."""

from pathlib import Path

from tests.execute.cli_runs import traced_run as _run


def test_the_torso_moves_to_the_posture_that_reaches_the_bowl_before_step_0(
    tmp_path: Path,
) -> None:
    # Layout seed 1 of the bowl scene puts the blue bowl where no arm reaches it from home.
    code, trace = _run(tmp_path, "pick the blue bowl into the brown box",
                       "--scene", "pick_place_bowl", "--seed", "1")
    torso = trace["torso"]
    assert torso["posture"] == "lean_1" and torso["moved"]
    assert torso["torso_rad"] == [-0.65, 1.18, 0.27]
    assert 2.0 < torso["duration_s"] < 4.0  # the waist turns 1.07 rad at 0.5 rad/s
    assert {s["posture"]: s["reached"] for s in torso["scores"]}["home"] == 0
    assert torso["why"].startswith("lean_1 reaches 4 of 4 steps")
    assert code == 0 and trace["succeeded"]
    for step in trace["steps"]:
        assert step["state"]["posture"] == "lean_1"  # held through the program


def test_a_program_home_serves_keeps_the_torso_still(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick the red lego and place it into the black cup")
    assert code == 0
    assert trace["torso"]["posture"] == "home" and not trace["torso"]["moved"]
    assert trace["torso"]["duration_s"] == 0.0


def test_between_calls_the_torso_moves_where_the_next_call_needs_it(tmp_path: Path) -> None:
    # Six objects, layout seed 0: lean_1 serves the lego's pick and place, not the black
    # cup's (steps 4-7); lean_2 reaches more of what is left. With both hands free after
    # the lego's release, both arms are parked and the torso moves, before step 4.
    _, trace = _run(tmp_path, "pick the red lego, the black cup, the penguin, the black "
                    "pen, the green bowl and the allen key into the brown box", "--scene",
                    "long_horizon_six_objects", "--seed", "0")
    torso = trace["torso"]
    assert torso["posture"] == "lean_1"
    (again,) = torso["rechosen"]
    assert (again["before_step"], again["from"], again["to"], again["moved"]) == (
        4, "lean_1", "lean_2", True)
    assert again["why"].startswith("lean_2 reaches 14 of 20 steps")
    assert 3.0 < again["duration_s"] < 6.0
    assert [s["state"]["posture"] for s in trace["steps"][:4]] == ["lean_1"] * 4
    assert trace["failure"] is None or trace["failure"]["step"] >= 4  # not the move
