"""A contract keypoint's description read as a query the resolver can answer from geometry
and colour: which part of the object, which of its points (relations and a height), across
from which other keypoint, of which colour.

The vocabulary is `grammar/keypoint_words.yaml` (documented there and in docs/perception.md).
The object's and the target's names are taken out first ("the black cup's rim": a rim); a
word the vocabulary lacks is kept as `unknown`, so that the resolver can say it fell back
instead of guessing silently.
"""

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.resources import data_dir


@dataclass(frozen=True)
class KeypointWords:
    """The vocabulary, by kind: part and relation names with their phrases (as word tuples),
    height fractions, the phrases that say which end a fraction counts from, references to
    other keypoints, colours (RGB 0..1) and fillers."""

    parts: Mapping[str, tuple[tuple[str, ...], ...]]
    relations: Mapping[str, tuple[tuple[str, ...], ...]]
    fractions: Mapping[tuple[str, ...], float]
    from_bottom: tuple[tuple[str, ...], ...]
    from_top: tuple[tuple[str, ...], ...]
    references: Mapping[str, tuple[tuple[str, ...], ...]]
    colours: Mapping[str, tuple[float, float, float]]
    fillers: frozenset[str]
    defaults: Mapping[str, str]

    def default(self, label: str) -> str:
        """The description a keypoint `label` falls back to."""
        return self.defaults.get(label, self.defaults["generic"])


def _phrases(values: Sequence[str]) -> tuple[tuple[str, ...], ...]:
    return tuple(sorted((tuple(_words(v)) for v in values), key=len, reverse=True))


@cache
def load_keypoint_words() -> KeypointWords:
    """The shipped vocabulary (raises ArtifactFileError or KeyError: a broken install)."""
    raw = read_yaml(data_dir("grammar") / "keypoint_words.yaml")
    return KeypointWords(
        parts={k: _phrases(v) for k, v in raw["parts"].items()},
        relations={k: _phrases(v) for k, v in raw["relations"].items()},
        fractions={tuple(_words(k)): float(v) for k, v in raw["fractions"].items()},
        from_bottom=_phrases(raw["fraction_from_bottom"]),
        from_top=_phrases(raw["fraction_from_top"]),
        references={k: _phrases(v) for k, v in raw["references"].items()},
        colours={k: (float(v[0]), float(v[1]), float(v[2])) for k, v in raw["colours"].items()},
        fillers=frozenset(raw["fillers"]),
        defaults={str(k): str(v) for k, v in raw["defaults"].items()},
    )


def _words(text: str) -> list[str]:
    """Lower-case words; a possessive "'s" and punctuation other than hyphens are spaces."""
    text = re.sub(r"['\u2019]s\b", " ", text.lower())
    return re.findall(r"[a-z0-9_]+(?:-[a-z0-9_]+)*", text)


@dataclass(frozen=True)
class KeypointQuery:
    """What a description asks for: `parts` from the region to the surface ("the cap's
    top": cap, top), `relations` by name, `height` as a fraction from the bottom (None:
    unsaid), `reference` as (kind, keypoint label) ("opposite grasp_left"), `colour` of the
    part, the phrases it was read from (`terms`) and the words it did not understand."""

    label: str
    description: str
    parts: tuple[str, ...]
    relations: frozenset[str]
    height: float | None
    reference: tuple[str, str] | None
    colour: str | None
    terms: tuple[str, ...]
    unknown: tuple[str, ...]

    @property
    def says_something(self) -> bool:
        """It names a part, a relation, a height, a reference or a colour."""
        return bool(self.parts or self.relations or self.height is not None
                    or self.reference or self.colour)

    @property
    def understood(self) -> bool:
        """Every word was understood and the description says something."""
        return not self.unknown and self.says_something


def _match(words: list[str], i: int, phrases: Sequence[tuple[str, ...]]) -> tuple[str, ...] | None:
    for phrase in phrases:
        if tuple(words[i:i + len(phrase)]) == phrase:
            return phrase
    return None


def _longest(words: list[str], i: int, table: Mapping[str, Sequence[tuple[str, ...]]]
             ) -> tuple[str, tuple[str, ...]] | None:
    """The name and phrase of the longest phrase of `table` at `i`."""
    found = [(name, p) for name, phrases in table.items() if (p := _match(words, i, phrases))]
    return max(found, key=lambda f: len(f[1])) if found else None


def parse_description(label: str, description: str, names: Sequence[str] = (),
                      target: str | None = None, labels: Sequence[str] = ()
                      ) -> KeypointQuery:
    """The query of keypoint `label`'s `description`; `names` are the object's names to take
    out, `target` the step's target (a relation "nearest the {target}"), `labels` the other
    keypoints a description may refer to."""
    vocabulary = load_keypoint_words()
    text = description
    # The target may be named in full or by its head noun ("nearest the box"): either
    # becomes the word "target" ("nearest the target"); the object's names go.
    aliases = {name: " " for name in names}
    if target:
        aliases.update({target: " target ", target.split()[-1]: " target "})
    for name in sorted(aliases, key=len, reverse=True):
        text = re.sub(rf"\b{re.escape(name)}\b", aliases[name], text, flags=re.IGNORECASE)
    words = _words(text)
    parts: list[str] = []
    relations: set[str] = set()
    terms: list[str] = []
    unknown: list[str] = []
    height: float | None = None
    reference_kind: str | None = None
    colour: str | None = None
    others = {tuple(_words(other)): other for other in labels if other != label}
    i = 0
    while i < len(words):
        fraction = _match(words, i, tuple(vocabulary.fractions))
        if fraction is not None:
            after = i + len(fraction)
            up = _match(words, after, vocabulary.from_bottom)
            down = _match(words, after, vocabulary.from_top)
            if up or down:
                value = vocabulary.fractions[fraction]
                height = value if up else 1.0 - value
                span = fraction + (up or down or ())
                terms.append(" ".join(span))
                i += len(span)
                continue
        candidates = []
        for kind, table in (("relation", vocabulary.relations), ("part", vocabulary.parts),
                            ("reference", vocabulary.references)):
            hit = _longest(words, i, table)
            if hit is not None:
                candidates.append((len(hit[1]), kind, hit))
        referent = _match(words, i, tuple(others))
        if candidates and (referent is None or max(candidates)[0] >= len(referent)):
            _, kind, (name, phrase) = max(candidates, key=lambda c: c[0])
            if kind == "relation":
                relations.add(name)
            elif kind == "part":
                parts.append(name)
            else:
                reference_kind = reference_kind or name  # the first says how
            terms.append(" ".join(phrase))
            i += len(phrase)
            continue
        if referent is not None:
            terms.append(others[referent])
            reference_kind = reference_kind or "opposite"
            i += len(referent)
            continue
        word = words[i]
        if word in vocabulary.colours and i + 1 < len(words) and words[i + 1] == "part":
            colour = word
            terms.append(f"{word} part")
            i += 2
            continue
        if word not in vocabulary.fillers:
            unknown.append(word)
        i += 1
    referred = next((others[w] for w in others if _contains(words, w)), None)
    reference = None if reference_kind is None or referred is None else (reference_kind, referred)
    return KeypointQuery(label, description, tuple(dict.fromkeys(parts)), frozenset(relations),
                         height, reference, colour, tuple(terms), tuple(unknown))


def _contains(words: list[str], phrase: tuple[str, ...]) -> bool:
    return any(tuple(words[k:k + len(phrase)]) == phrase for k in range(len(words)))
