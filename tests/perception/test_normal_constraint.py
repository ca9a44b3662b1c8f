"""The contract's normal constraint as the resolver checks it: parsed from filled contracts,
a surface keypoint's normal against upright, horizontal and ranges, a grasp's closing line
against its approach class, and the words a failure uses."""

from pathlib import Path

import numpy as np
import pytest

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.perception.normal_constraint import NO_CONSTRAINT, NormalConstraint

FILLED = Path(__file__).resolve().parents[2] / "skills" / "filled"


def _tilted(degrees: float, level: bool = False) -> np.ndarray:
    """A unit vector `degrees` from +z (or, `level`, above the xy plane), leaning along x."""
    angle = np.radians(90.0 - degrees if level else degrees)
    return np.array([np.sin(angle), 0.0, np.cos(angle)])


def test_every_shipped_contract_parses_and_a_press_is_upright_within_15() -> None:
    seen = {NormalConstraint.from_contract(read_yaml(path)["spec"]["contract"]).constraint
            for path in FILLED.rglob("*.yaml")}
    # No shipped step grasps from the side since bottles are taken by the cap (horizontal
    # is measured below, and the compiler's side grasps in tests/compile).
    assert seen == {"upright", "range", "none"}
    press = read_yaml(next((FILLED / "Press").glob("push-button--*.yaml")))
    assert NormalConstraint.from_contract(press["spec"]["contract"]) == NormalConstraint(
        "upright", 15.0)
    assert NormalConstraint.from_contract({"keypoints": {}}) == NO_CONSTRAINT
    ranged = {"normal": {"constraint": "range", "tolerance_deg": 5.0, "range_deg": [30, 60],
                         "reference": "world_z"}}
    assert NormalConstraint.from_contract(ranged) == NormalConstraint(
        "range", 5.0, (30.0, 60.0), "world_z")


def test_upright_measures_from_plus_z_and_a_face_looking_down_fails() -> None:
    upright = NormalConstraint("upright", 15.0)
    assert upright.check("press_point", _tilted(0.0)).passes
    assert upright.check("press_point", _tilted(15.0)).passes
    check = upright.check("pivot", _tilted(31.2))
    assert check.angle_deg == pytest.approx(31.2)
    assert not check.passes
    assert upright.check("press_point", -_tilted(0.0)).angle_deg == pytest.approx(180.0)
    assert not upright.check("press_point", None).passes  # no normal: never passes
    assert np.isnan(upright.check("press_point", None).angle_deg)


def test_horizontal_measures_from_the_plane_either_side() -> None:
    horizontal = NormalConstraint("horizontal", 20.0)
    assert horizontal.check("press_point", _tilted(10.0, level=True)).passes
    assert horizontal.check("press_point", -_tilted(10.0, level=True)).passes
    check = horizontal.check("press_point", _tilted(25.0, level=True))
    assert (check.angle_deg, check.passes) == (pytest.approx(25.0), False)


def test_a_range_takes_its_tolerance_on_both_ends_from_its_reference() -> None:
    from_z = NormalConstraint("range", 5.0, (30.0, 60.0), "world_z")
    assert [from_z.check("press_point", _tilted(a)).passes for a in (24, 26, 45, 64, 66)] == [
        False, True, True, True, False]
    from_plane = NormalConstraint("range", 5.0, (30.0, 60.0), "world_xy")
    assert from_plane.check("press_point", _tilted(45.0, level=True)).passes
    assert not from_plane.check("press_point", -_tilted(45.0, level=True)).passes  # below


def test_a_grasp_checks_its_closing_line_against_the_approach_not_its_contacts() -> None:
    upright = NormalConstraint("upright", 20.0)
    assert not upright.applies_to("grasp_left")  # a contact's normal says nothing
    assert upright.applies_to("grasp_right")  # the line from grasp_left to it
    assert upright.check("grasp_right", _tilted(20.0, level=True)).passes
    assert not upright.check("grasp_right", -_tilted(21.0, level=True)).passes
    assert not NormalConstraint("horizontal", 20.0).applies_to("grasp_right")  # any line
    tilted = NormalConstraint("range", 10.0, (30.0, 60.0), "world_z")  # approach 45° off
    assert tilted.check("grasp_right", _tilted(54.9, level=True)).passes
    assert not tilted.check("grasp_right", _tilted(56.0, level=True)).passes
    assert not NO_CONSTRAINT.applies_to("press_point")


def test_what_a_failure_says_and_bad_constraints() -> None:
    assert NormalConstraint("upright", 15.0).describe("press_point") == (
        "normal is within 15° of upright")
    assert NormalConstraint("range", 5.0, (30.0, 60.0), "world_xy").describe("pivot") == (
        "normal is within 5° of 30 .. 60° from world_xy")
    assert NormalConstraint("upright", 20.0).describe("grasp_right") == (
        "closing line from grasp_left is within 20° of level, as an upright grasp's must be")
    assert NormalConstraint("range", 5.0, (30.0, 60.0), "world_z").describe(
        "grasp_right") == ("closing line from grasp_left is within 50° of level, as a "
                           "30 .. 60° from world_z grasp's must be")
    with pytest.raises(ValueError) as caught:
        NormalConstraint("sideways", 10.0)
    assert str(caught.value) == ("unknown normal constraint 'sideways'; known: upright, "
                                 "horizontal, range, none")
    with pytest.raises(ValueError) as caught:
        NormalConstraint("range", 10.0, (0.0, 30.0), "world_x")
    assert str(caught.value) == ("a range normal needs range_deg and a reference in "
                                 "world_z, world_xy; got (0.0, 30.0) from world_x")
