"""docs/dsl.md: its examples parse, and it names every primitive and symbol."""

import re
from pathlib import Path

import pytest

from maniskill.dsl.formatter import format_file
from maniskill.dsl.parser import parse_text
from maniskill.dsl.primitive_catalog import PRIMITIVES, SYMBOLS
from maniskill.dsl.source_reader import SourceText

DOC = (Path(__file__).resolve().parents[2] / "docs/dsl.md").read_text(encoding="utf-8")
EXAMPLES = re.findall(r"```\n(.*?)```", DOC, re.S)


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda e: e.split()[0] + " " + e.split()[1])
def test_every_example_parses_and_is_canonical(example: str) -> None:
    kind = ".contract" if example.startswith("contract") else ".skill"
    parsed = parse_text(SourceText("doc" + kind, example))
    assert parsed.declarations
    assert format_file(parsed) == example


def test_examples_cover_every_declaration_kind() -> None:
    starts = {e.split()[0] for e in EXAMPLES}
    assert starts == {"predicate", "offset", "tolerance", "atomic", "meta", "contract"}


def test_every_primitive_and_symbol_is_documented() -> None:
    for name in PRIMITIVES:
        assert f"| `{name}` |" in DOC, name
    for forms in SYMBOLS.values():
        for form in forms:
            assert f"`{form.name}" in DOC, form.name
