"""The closed word lists of instructions (grammar/instruction_words.yaml)."""

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.resources import data_dir


@dataclass(frozen=True)
class InstructionWords:
    """Word lists by role; phrases are tuples of words."""

    determiners: frozenset[str]
    pronouns: frozenset[str]
    possessive_pronouns: frozenset[str]
    clause_separators: tuple[tuple[str, ...], ...]
    clause_openers: tuple[tuple[str, ...], ...]
    destination_prepositions: tuple[tuple[str, ...], ...]
    locations: frozenset[str]
    fillers: frozenset[str]
    destination_verb: str
    take_verb: str
    put_down_verb: str
    quantifiers: Mapping[str, int | None]


def _phrases(values: list[str]) -> tuple[tuple[str, ...], ...]:
    # Longest first, so that "on top of" wins over "on".
    return tuple(sorted((tuple(v.split()) for v in values), key=len, reverse=True))


@cache
def load_instruction_words() -> InstructionWords:
    """The shipped word lists.

    Raises:
        ArtifactFileError: the file cannot be read (see `read_yaml`; a broken installation).
        KeyError: the file lacks a list (a broken installation).
    """
    raw = read_yaml(data_dir("grammar") / "instruction_words.yaml")
    return InstructionWords(
        determiners=frozenset(raw["determiners"]),
        pronouns=frozenset(raw["pronouns"]),
        possessive_pronouns=frozenset(raw["possessive_pronouns"]),
        clause_separators=_phrases(raw["clause_separators"]),
        clause_openers=_phrases(raw["clause_openers"]),
        destination_prepositions=_phrases(raw["destination_prepositions"]),
        locations=frozenset(raw["locations"]),
        fillers=frozenset(raw["fillers"]),
        destination_verb=raw["destination_verb"],
        take_verb=raw["take_verb"],
        put_down_verb=raw["put_down_verb"],
        quantifiers=dict(raw["quantifiers"]),
    )
