"""Property: any mutation of a valid library raises only the DSL's own errors.

Hypothesis mutates one shipped source at a time (deleting, inserting,
duplicating, swapping and replacing text, bytes included) and checks the whole
library; the result must be a library or a `DslError`, never anything else,
and each case must finish within the deadline.
"""

from datetime import timedelta

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from maniskill.dsl.checker import check_sources
from maniskill.dsl.formatter import format_file
from maniskill.dsl.parser import parse_text
from maniskill.dsl.source_reader import SourceText, decode_source
from maniskill.exceptions import DslError
from maniskill.resources import data_dir

SOURCES = {
    str(p.relative_to(p.parent.parent)): p.read_bytes()
    for folder in ("skills", "contracts")
    for p in sorted(data_dir(folder).iterdir())
    if p.suffix in (".skill", ".contract")
}
NAMES = sorted(SOURCES)

TOKENS = [
    "{",
    "}",
    "(",
    ")",
    ":",
    ",",
    ".",
    "..",
    "?",
    "|",
    "->",
    "=",
    '"',
    "#",
    "\n",
    " ",
    "atomic",
    "skill",
    "meta",
    "contract",
    "stage",
    "keypoint",
    "normal",
    "offset",
    "class",
    "tolerance",
    "primitive",
    "when",
    "not",
    "none",
    "held",
    "target",
    "Grasp",
    "Pick",
    "MoveTo",
    "lift",
    "above",
    "close",
    "precise",
    "1e309",
    "-0",
    "deg",
    "cm",
    "x",
    "\\",
    "\x00",
    "\xff",
    "é",
    "\t",
]


@st.composite
def mutated_library(draw: st.DrawFn) -> dict[str, bytes]:
    name = draw(st.sampled_from(NAMES))
    data = bytearray(SOURCES[name])
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "insert", "token", "duplicate", "swap", "byte"]))
        at = draw(st.integers(0, len(data)))
        if kind == "delete":
            del data[at : at + draw(st.integers(1, 40))]
        elif kind == "insert":
            data[at:at] = draw(st.text(max_size=12)).encode("utf-8", "surrogatepass")
        elif kind == "token":
            data[at:at] = draw(st.sampled_from(TOKENS)).encode("utf-8")
        elif kind == "byte":
            data[at:at] = bytes([draw(st.integers(0, 255))])
        else:
            lines = bytes(data).split(b"\n")
            i = draw(st.integers(0, len(lines) - 1))
            j = draw(st.integers(0, len(lines) - 1))
            if kind == "duplicate":
                lines.insert(i, lines[j])
            else:
                lines[i], lines[j] = lines[j], lines[i]
            data = bytearray(b"\n".join(lines))
    return {**SOURCES, name: bytes(data)}


def check_library(sources: dict[str, bytes]) -> None:
    files = [parse_text(decode_source(path, data)) for path, data in sources.items()]
    check_sources(files)


def test_the_unmutated_library_is_valid() -> None:
    check_library(SOURCES)


@settings(
    max_examples=2000,
    deadline=timedelta(milliseconds=1000),
    suppress_health_check=[HealthCheck.too_slow],
    derandomize=True,
)
@given(mutated_library())
def test_mutations_raise_only_dsl_errors(sources: dict[str, bytes]) -> None:
    try:
        check_library(sources)
    except DslError as error:
        assert str(error)


@settings(
    max_examples=1000,
    deadline=timedelta(milliseconds=1000),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
    derandomize=True,
)
@given(mutated_library())
def test_formatting_any_parseable_mutation_keeps_its_meaning(sources: dict[str, bytes]) -> None:
    for path, data in sources.items():
        if data == SOURCES[path]:
            continue
        try:
            parsed = parse_text(decode_source(path, data))
        except DslError:
            continue
        formatted = format_file(parsed)
        reparsed = parse_text(SourceText(path, formatted))
        assert reparsed == parsed
        assert [c.text.rstrip() for c in reparsed.comments] == [
            c.text.rstrip() for c in parsed.comments
        ]
        assert format_file(reparsed) == formatted
