"""`msf run` moves the torso to the program's posture before step 0, and to another where a
contact run does not compile in it, in MuJoCo."""

from pathlib import Path

from tests.execute.cli_runs import traced_run as _run


def test_the_torso_moves_to_the_posture_that_reaches_the_bowl_before_step_0(
    tmp_path: Path,
) -> None:
    # Layout seed 7 of the bowl scene puts the blue bowl where no arm reaches it from home,
    # nor from either lean or the tall torso: only the lowered, upright torso does.
    code, trace = _run(tmp_path, "pick the blue bowl into the brown box",
                       "--scene", "pick_place_bowl", "--seed", "7")
    torso = trace["torso"]
    assert torso["posture"] == "upright" and torso["moved"]
    assert torso["torso_rad"] == [-0.77, 1.57, 0.8]
    assert 3.2 < torso["duration_s"] < 4.5  # torso_joint3 turns 1.6 rad at 0.5 rad/s
    assert {s["posture"]: s["reached"] for s in torso["scores"]} == {
        "upright": 4, "home": 0, "lean_2": 0, "lean_1": 0, "tall": 0}
    assert torso["why"].startswith("upright reaches 4 of 4 steps")
    assert code == 0 and trace["succeeded"]
    for step in trace["steps"]:
        assert step["state"]["posture"] == "upright"  # held through the program


def test_a_program_home_serves_keeps_the_torso_still(tmp_path: Path) -> None:
    code, trace = _run(tmp_path, "pick the red lego and place it into the black cup")
    assert code == 0
    assert trace["torso"]["posture"] == "home" and not trace["torso"]["moved"]
    assert trace["torso"]["duration_s"] == 0.0


def test_an_object_out_of_the_chosen_postures_reach_is_picked_with_the_torso_moved(
        tmp_path: Path) -> None:
    # Tool scene, layout seed 1: every posture reaches the screwdriver's four waypoint sets,
    # home cheapest; but in home the carry to the box does not compile. Both hands free
    # before step 0, the next posture in the chooser's order where the pick and place
    # compiles is taken, and the torso moves there first.
    code, trace = _run(tmp_path, "pick the red screwdriver by the handle into the brown box",
                       "--scene", "pick_place_tool", "--seed", "1")
    torso = trace["torso"]
    assert torso["posture"] == "home" and not torso["moved"]
    (again,) = torso["rechosen"]
    assert (again["before_step"], again["from"], again["to"], again["moved"]) == (
        0, "home", "tall", True)
    assert again["why"].startswith("step 0 (Grasp) does not compile in home: no free arm ")
    assert again["tried"] == []  # tall, the first tried, compiles
    assert 0.5 < again["duration_s"] < 3.0
    assert [s["state"]["posture"] for s in trace["steps"]] == ["tall"] * 4
    assert code == 0 and trace["succeeded"]


def test_where_no_posture_compiles_the_run_the_failure_names_each_one_tried(
        tmp_path: Path) -> None:
    # Bowl scene, layout seed 5: the white bowl, 23 cm in front of the torso, is picked and
    # placed in no posture (the lowered, upright torso chosen reaches its waypoints, not its
    # joint paths: the right arm meets the torso, the left does not reach).
    code, trace = _run(tmp_path, "pick the white bowl into the brown box", "--scene",
                       "pick_place_bowl", "--seed", "5")
    assert code == 2 and trace["failure"]["step"] == 0
    assert trace["failure"]["stage"] == "compile"
    (again,) = trace["torso"]["rechosen"]
    assert (again["before_step"], again["to"], again["moved"]) == (0, None, False)
    assert again["why"] == (f"step 0 (Grasp) does not compile in {again['from']}, nor in any "
                            "other posture")
    tried = [t.split(":")[0] for t in again["tried"]]
    assert sorted([again["from"], *tried]) == ["home", "lean_1", "lean_2", "tall", "upright"]
    assert all(": step 0 (Grasp) failed: no free arm can do it on white_bowl" in t
               for t in again["tried"])


def test_an_object_out_of_reach_in_the_posture_held_moves_the_torso_before_its_grasp(
        tmp_path: Path) -> None:
    # Cable and towel scene, layout seed 15: the posture chosen (home) does not reach the
    # USB cable's top centre, a pre-condition of its grasp; another posture may (reach
    # depends on the torso), so the torso moves to the first where the run compiles.
    code, trace = _run(tmp_path, "pick the black usb cable into the brown box", "--scene",
                       "pick_place_cable_towel", "--seed", "15")
    (again,) = trace["torso"]["rechosen"]
    assert (again["before_step"], again["from"], again["to"], again["moved"]) == (
        0, "home", "tall", True)
    assert again["why"] == (
        "step 0 (Grasp) fails at stage 'pre' in home: reachable(black_usb_cable) is false: "
        "no free arm (left, right) reaches its top centre [0.272, -0.295, 0.76] m within 20 mm")
    assert trace["steps"][0]["pre"][-1]["value"]
    assert code == 0 and trace["succeeded"]


def test_a_held_object_is_carried_along_when_the_torso_moves_between_calls(
        tmp_path: Path) -> None:
    # Bottle and cup scene, layout seed 4: the green bottle's pick compiles in tall; between
    # the Pick and the Place call, the bottle hanging from its cap, the settle into the box
    # is 14.5 mm out of the right arm's reach there. The torso moves to lean_1 with the
    # bottle in hand (checked against the scene with it), and the Place's first step finds
    # it held. The steps tried in lean_1 see the bottle where it hangs now: taken as seen
    # before the lift, its points would be moved up a second time (9.5 cm over the tool)
    # and the release's withdraw would run into them.
    code, trace = _run(tmp_path, "pick the green bottle into the brown box", "--scene",
                       "pick_place_bottle_cup", "--seed", "4")
    (again,) = trace["torso"]["rechosen"]
    assert (again["before_step"], again["from"], again["to"], again["tried"],
            again["held"]) == (2, "tall", "lean_1", [], ["green_bottle"])
    assert again["why"].startswith("step 2 (MoveTo) does not compile in tall: IK failed "
                                   "(not_converged) for the right arm")
    assert [s["state"]["posture"] for s in trace["steps"]] == [
        "tall", "tall", "lean_1", "lean_1"]
    assert trace["steps"][2]["pre"][0]["condition"] == "holding(green_bottle)"
    assert trace["steps"][2]["pre"][0]["value"]
    assert code == 0 and trace["succeeded"]


def test_a_place_that_needs_another_posture_is_not_refused_at_the_lift_before_it(
        tmp_path: Path) -> None:
    # Bowl scene, layout seed 8: after the red bowl's grasp (home), the lift's look-ahead
    # finds the Place's transit over the box in front of the robot taking the left arm into
    # the torso. The torso may not move during the Pick, but it may before the Place: the
    # lift goes, and before the Place the torso moves to lean_1 with the bowl in hand.
    code, trace = _run(tmp_path, "pick the red bowl into the brown box", "--scene",
                       "pick_place_bowl", "--seed", "8")
    lift = trace["steps"][1]
    assert lift["deferred"]["step"] == 2
    assert lift["deferred"]["why"] == "a call's first step, where the torso may move first"
    assert lift["deferred"]["evidence"].startswith("IK failed (self_collision) for the left arm")
    (again,) = trace["torso"]["rechosen"]
    assert (again["before_step"], again["from"], again["to"], again["moved"],
            again["held"]) == (2, "home", "lean_1", True, ["red_bowl"])
    assert code == 0 and trace["succeeded"]
