"""Small library sources for DSL tests, and helpers to load them."""

import shutil
from pathlib import Path

import pytest

from maniskill.dsl.diagnostics import DslDiagnostics
from maniskill.dsl.loader import load_library
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir

#: Class tables and predicates every small test library starts from (lines 1-5).
PRELUDE = """\
predicate holding(object) "the arm holds it" = holds(object)
predicate free() "the gripper is empty" = holds(nothing)
offset class close = 0.15 .. 0.35 x, floor 1 cm, ceiling 5 cm
tolerance class precise = position 2 .. 5 mm, orientation 2 .. 5 deg
tolerance class loose = position 15 .. 40 mm, orientation 10 .. 20 deg
"""

#: A valid atomic skill (lines 6-18 after PRELUDE) and its contract.
GRAB = """\
atomic skill Grab(held) {
  contact: establish
  arms: single
  verbs: "grab"
  pre: free
  post: holding(held)
  stage near {
    primitive: approach_along(anchor: grasp_frame(a, b), direction: approach)
    offset: ? of held.height
    tolerance: ?
    gripper: close  touches: held
  }
}
"""

GRAB_CONTRACT = """\
contract Grab {
  keypoint a on held: ?
  keypoint b on held: "the other side"
  normal: ? tolerance 20 deg
}
"""


def copy_shipped_sources(root: Path) -> Path:
    """A copy of the shipped skills/ and contracts/ (no filled artifacts) under `root`."""
    for folder in ("skills", "contracts"):
        shutil.copytree(data_dir(folder), root / folder,
                        ignore=shutil.ignore_patterns("filled"))
    return root


def load(paths: list[Path]) -> SkillLibrary:
    return load_library(paths).library


def diagnostics_of(paths: list[Path], root: Path) -> list[str]:
    """Every diagnostic as `file:line:col: message` (file relative to `root`)."""
    with pytest.raises(DslDiagnostics) as caught:
        load_library(paths)
    out = []
    for d in caught.value.diagnostics:
        rel = Path(d.pos.path).relative_to(root) if Path(d.pos.path).is_absolute() else d.pos.path
        out.append(f"{rel}:{d.pos.line}:{d.pos.col}: {d.message}")
    return out
