"""`msf fmt`'s formatter: canonical, idempotent, comment-preserving, meaning-preserving."""

from pathlib import Path

import pytest

from maniskill.dsl.ast import PredicateDecl
from maniskill.dsl.formatter import format_file, number, quote
from maniskill.dsl.parser import parse_file, parse_text
from maniskill.dsl.source_reader import SourceText
from maniskill.resources import data_dir

SHIPPED = sorted([*data_dir("skills").glob("*.skill"), *data_dir("contracts").glob("*.contract")])

MESSY = """\
# header


predicate   a(x,y)   "say \\"hi\\""  =  sensed   # trailing
predicate b() "m" = sensed
atomic skill   X(held, target ?) { contact : none   # why
  arms: single
  pre: a(held, target),
       not b   # inside a field
  # before stage
  stage s when m { primitive: lift( direction : world_up ) offset: ? of held.height tolerance: ?
  # inside
  }
  # before close
}
meta skill P(held) = X(held) -> X(held, lift) verbs: "p"
meta skill Q(held) =
   X(held)
   # mid comment
   verbs: "q"
contract X { keypoint k on held: ?   normal: 30..60 deg from world_z tolerance 2.50 deg }
"""

MESSY_FORMATTED = """\
# header

predicate a(x, y) "say \\"hi\\"" = sensed  # trailing
predicate b() "m" = sensed

atomic skill X(held, target?) {  # why
  contact: none
  arms: single
  # inside a field
  pre: a(held, target), not b

  # before stage
  stage s when m {
    primitive: lift(direction: world_up)
    offset: ? of held.height
    tolerance: ?
    # inside
  }
  # before close
}

meta skill P(held) = X(held) -> X(held, @lift)
  verbs: "p"

# mid comment
meta skill Q(held) = X(held)
  verbs: "q"

contract X {
  keypoint k on held: ?
  normal: 30 .. 60 deg from world_z tolerance 2.5 deg
}
"""


def fmt(text: str, path: str = "t.skill") -> str:
    return format_file(parse_text(SourceText(path, text)))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_sources_are_canonical(path: Path) -> None:
    assert format_file(parse_file(path)) == path.read_text(encoding="utf-8")


def test_messy_source_gets_the_canonical_layout() -> None:
    assert fmt(MESSY) == MESSY_FORMATTED


def test_formatting_is_idempotent() -> None:
    once = fmt(MESSY)
    assert fmt(once) == once


def test_formatting_keeps_the_meaning_and_every_comment() -> None:
    before = parse_text(SourceText("t.skill", MESSY))
    after = parse_text(SourceText("t.skill", fmt(MESSY)))
    assert after == before
    assert [c.text for c in after.comments] == [c.text for c in before.comments]


def test_empty_and_comment_only_files() -> None:
    assert fmt("") == ""
    assert fmt("\n\n# just this\n\n") == "# just this\n"


@pytest.mark.parametrize(
    ("value", "text"), [(2.0, "2"), (0.15, "0.15"), (-120.0, "-120"), (1e-05, "1e-05")]
)
def test_numbers_are_written_shortest(value: float, text: str) -> None:
    assert number(value) == text
    assert float(text) == value


def test_strings_escape_quotes_and_backslashes() -> None:
    text = 'a "b" \\ c'
    assert quote(text) == '"a \\"b\\" \\\\ c"'
    source = "predicate p() " + quote(text) + " = sensed\n"
    (decl,) = parse_text(SourceText("t.skill", source)).declarations
    assert isinstance(decl, PredicateDecl) and decl.meaning == text
