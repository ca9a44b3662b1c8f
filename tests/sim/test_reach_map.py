"""The robot's reach map: what the shipped file says, how a point is looked up, bad files."""

import shutil
from pathlib import Path

import pytest

from maniskill.robot.robot_spec import default_robot_dir
from maniskill.sim.reach_map import (
    ReachGrid,
    default_reach_map,
    load_reach_map,
    parse_reach_map,
    reach_map_path,
)
from maniskill.sim.scene_errors import ReachMapError


def test_the_shipped_map_is_measured_for_the_shipped_robot_files() -> None:
    reach = default_reach_map()
    reach.check_robot()
    assert reach.postures == ("home", "lean_2", "lean_1", "upright", "tall")
    assert reach.arms == ("left", "right")
    assert reach.hand_width == pytest.approx(0.14)


def test_each_arm_reaches_its_own_side_top_down_at_home() -> None:
    reach = default_reach_map()
    for x in (0.30, 0.38, 0.46, 0.54):
        for y in (0.06, 0.18, 0.30, 0.42):
            assert reach.reached("home", "left", "top_down", x, y), (x, y)
            assert reach.reached("home", "right", "top_down", x, -y), (x, -y)
    assert not reach.reached("home", "left", "top_down", 0.46, -0.26)
    assert not reach.reaches(0.66, 0.0)
    assert not reach.reaches(0.45, 0.75)


def test_side_grasps_are_reached_only_across_the_body() -> None:
    reach = default_reach_map()
    assert reach.reached("home", "left", "side", 0.46, -0.26)
    assert not reach.reached("home", "left", "side", 0.46, 0.26)
    assert reach.reached("home", "right", "side", 0.46, 0.26)


def test_the_upright_torso_carries_less_far_than_home() -> None:
    reach = default_reach_map()
    assert ("home", "left") in reach.carried_to(0.50, 0.30)
    assert ("upright", "left") not in reach.carried_to(0.50, 0.30)
    assert ("upright", "left") in reach.carried_to(0.30, 0.30)


def test_a_point_between_nodes_needs_every_node_around_it() -> None:
    grid = ReachGrid(x0=0.2, y0=-0.1, cell=0.1, nx=3, ny=3)
    assert set(grid.around(0.25, -0.05)) == {(0, 0), (0, 1), (1, 0), (1, 1)}
    assert grid.around(0.3, 0.0) == ((1, 1),)
    assert set(grid.around(0.4, 0.05)) == {(2, 1), (2, 2)}
    assert grid.around(0.41, 0.0) == ()
    reach = default_reach_map()
    # Along x = 0.30 m, the first node (from the right) where the left arm reaches at home.
    counts = reach.counts[("home", "left", "top_down")][2]
    full = reach.full("top_down")
    j = next(k for k in range(len(counts) - 1) if counts[k] < full <= min(counts[k + 1:k + 3]))
    x, y = reach.grid.node(2, j)
    assert not reach.reached("home", "left", "top_down", x, y + 0.02)
    assert reach.reached("home", "left", "top_down", x, y + 0.04)
    assert reach.reached("home", "left", "top_down", x, y + 0.06)


def test_a_malformed_map_is_refused_with_what_is_wrong() -> None:
    text = reach_map_path().read_text(encoding="utf-8").replace("nx: 12", "nx: 11")
    with pytest.raises(ReachMapError) as raised:
        parse_reach_map(text, "reach_map.yaml")
    assert str(raised.value) == ("reach_map.yaml: not a reach map: maps.home.left.top_down "
                                 "is (12, 26), not 11 x 26")


def test_a_missing_map_says_how_to_make_one(tmp_path: Path) -> None:
    with pytest.raises(ReachMapError) as raised:
        load_reach_map(tmp_path)
    assert str(raised.value) == (f"{tmp_path / 'reach_map.yaml'}: cannot read the reach map "
                                 "(No such file or directory); run `python -m "
                                 "maniskill.compile.reach_survey`")


def test_a_map_of_other_robot_files_is_stale(tmp_path: Path) -> None:
    robot = tmp_path / "r1lite"
    shutil.copytree(default_robot_dir(), robot)
    yaml_file = robot / "robot.yaml"
    yaml_file.write_text(yaml_file.read_text(encoding="utf-8") + "\n# changed\n",
                         encoding="utf-8")
    reach = load_reach_map(robot)
    with pytest.raises(ReachMapError, match=r"^the reach map was measured for robot files "
                       r"sha256:[0-9a-f]{12}\.\.\., they are now sha256:[0-9a-f]{12}\.\.\.; "
                       r"run `python -m maniskill.compile.reach_survey`$"):
        reach.check_robot(robot)
