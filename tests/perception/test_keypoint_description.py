"""Contract descriptions read as queries: parts (region to surface), relations, heights,
references to other keypoints and colours, with the words not understood kept; every
description of the shipped artifacts is understood."""

from pathlib import Path

import pytest

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.perception.keypoint_description import KeypointQuery, parse_description

LABELS = ("grasp_left", "grasp_right")


def _query(description: str, label: str = "grasp_left", names: tuple[str, ...] = ("cup",),
           target: str | None = None) -> KeypointQuery:
    return parse_description(label, description, names, target, LABELS)


@pytest.mark.parametrize(("description", "label", "parts", "relations", "height", "reference"), [
    ("the point of the cup's body nearest the robot, at a third of its height", "grasp_left",
     ("body",), {"nearest_robot"}, 1 / 3, None),
    ("the point of the cup's wall farthest from the robot, opposite grasp_left, at the same "
     "height", "grasp_right", ("wall",), {"farthest_robot", "same_height"}, None,
     ("opposite", "grasp_left")),
    ("the point of the cup's wall nearest the robot, a third of the way down from its tip",
     "grasp_left", ("wall",), {"nearest_robot"}, 2 / 3, None),
    ("a point on the left edge of the cup's cap's top, seen from the robot", "grasp_left",
     ("edge", "cap", "top"), {"left", "seen_from_robot"}, None, None),
    ("a point on the cup's rim on the side nearest the robot, inner face", "grasp_left",
     ("rim", "side"), {"inside", "nearest_robot"}, None, None),
    ("the point under grasp_left, pinching the edge from below", "grasp_right", ("edge",),
     set(), None, ("under", "grasp_left")),
    ("the point of the top face two finger-widths farther in than grasp_left",
     "grasp_right", ("top",), set(), None, ("inward", "grasp_left")),
])
def test_a_description_becomes_its_query(description: str, label: str, parts: tuple[str, ...],
                                         relations: set[str], height: float | None,
                                         reference: tuple[str, str] | None) -> None:
    query = _query(description, label)
    assert (query.parts, set(query.relations), query.reference) == (parts, relations, reference)
    assert query.height == (None if height is None else pytest.approx(height, abs=1e-3))
    assert query.understood and query.unknown == ()


def test_a_coloured_part_and_the_target_by_name_or_head_noun() -> None:
    yellow = _query("a point on the left side of the lego tower's yellow part, seen from the "
                    "robot", names=("lego tower",))
    assert (yellow.colour, yellow.parts, yellow.terms) == (
        "yellow", ("side",), ("on the left", "side", "yellow part", "seen from the robot"))
    for said in ("the brown box", "the box"):
        lip = _query(f"the point of the cup's rim nearest {said}", "pivot", target="brown box")
        assert (lip.parts, set(lip.relations)) == (("rim",), {"nearest_target"})
    opening = _query("the centre of the brown box's opening", "target_point",
                     target="brown box")
    assert (opening.parts, opening.relations, opening.unknown) == (
        ("centre", "opening"), frozenset(), ())


def test_words_it_does_not_know_are_kept_not_guessed() -> None:
    query = _query("the shiny bit near the sticker")
    assert query.unknown == ("shiny", "bit", "near", "sticker") and not query.understood
    assert not _query("the point of the cup").understood  # nothing said of where


def test_every_shipped_description_is_understood() -> None:
    root = Path(__file__).parents[2] / "skills" / "filled"
    queries = []
    for path in sorted(root.rglob("*.yaml")):
        document = read_yaml(path)
        metadata, keypoints = document["metadata"], document["spec"]["contract"]["keypoints"]
        for label, entry in keypoints.items():
            queries.append(parse_description(label, entry["description"],
                                             [metadata["object"]], metadata.get("target"),
                                             list(keypoints)))
    assert len(queries) > 300
    assert [q.description for q in queries if not q.understood] == []
