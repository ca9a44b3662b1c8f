"""The offline agent's knowledge: the reviewable data files in `maniskill/fill/knowledge/`.

`shape_families.yaml` (what kinds of objects are and how they are grasped),
`context_rules.yaml` (what later steps of a meta skill require) and
`class_choice.yaml` (offset, tolerance and parameter choices by stage and
size). This module only reads them into typed records and matches them; it
holds no knowledge of its own.
"""

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from maniskill.artifacts.hashing import content_hash
from maniskill.artifacts.yaml_io import load_yaml
from maniskill.exceptions import FillError
from maniskill.fill.fill_request import FillRequest, Kappa

KNOWLEDGE_DIR = Path(__file__).resolve().parent / "knowledge"


@dataclass(frozen=True)
class Family:
    """A kind of object: how to recognise it and what is known about it."""

    name: str
    keywords: tuple[str, ...]
    shapes: tuple[str, ...]
    size: str
    rigidity: str
    descriptions: dict[str, str]  # keypoint label -> description template
    normals: dict[str, str]  # kind of contact -> normal class


@dataclass(frozen=True)
class ContextRule:
    """A joint-generation rule: when a step matches, what its contract must be."""

    id: str
    skill: str
    mode: str | None
    downstream: tuple[str, ...]
    target_is_held: bool
    contract: dict[str, str]
    defaults: dict[str, str]
    why: str


@dataclass(frozen=True)
class ObjectFacts:
    """What the agent concluded about an object, and where it came from."""

    family: Family
    size: str
    rigidity: str
    source: str  # "given" (kappa), "name" (a keyword), "default"


@dataclass(frozen=True)
class Knowledge:
    """All three files, typed."""

    families: tuple[Family, ...]
    default: Family
    part_grasp: dict[str, str]
    place_hint_words: frozenset[str]
    normal_of_keypoint: dict[str, str]
    generic_keypoint: str
    rules: tuple[ContextRule, ...]
    classes: dict[str, Any]
    digest: str

    def object_facts(self, name: str, kappa: Kappa | None) -> ObjectFacts:
        """The family, size and rigidity of `name`: kappa's size and rigidity when
        given; the family from a keyword of the name, else kappa's shape, else the
        conservative default."""
        words = set(name.lower().replace("-", " ").split())
        by_name = next((f for f in self.families if words & set(f.keywords)), None)
        by_shape = None
        if kappa is not None and kappa.shape is not None:
            by_shape = next((f for f in self.families if kappa.shape in f.shapes), None)
        if kappa is not None and (by_shape is not None or kappa.size or kappa.rigidity):
            # A name keyword is more specific than a shape word ("cylindrical" fits
            # bottles and cups alike), so the name picks the family when it can.
            family = by_name or by_shape or self.default
            return ObjectFacts(
                family,
                kappa.size or family.size,
                kappa.rigidity or family.rigidity,
                "given",
            )
        if by_name is not None:
            return ObjectFacts(by_name, by_name.size, by_name.rigidity, "name")
        return ObjectFacts(self.default, self.default.size, self.default.rigidity, "default")

    def part_hints(self, hints: tuple[str, ...]) -> list[str]:
        """The hints that name a part of the object (not where it goes)."""
        return [h for h in hints if h.split()[:1] and h.split()[0] not in self.place_hint_words]

    def matching_rule(self, skill: str, request: FillRequest) -> ContextRule | None:
        """The first context rule whose `when` matches the step."""
        for rule in self.rules:
            if rule.skill != skill or (rule.mode is not None and rule.mode != request.mode):
                continue
            if rule.target_is_held and request.target != request.object:
                continue
            if all(follows(pattern, request.downstream) for pattern in rule.downstream):
                return rule
        return None


def follows(pattern: str, downstream: tuple[str, ...]) -> bool:
    """Whether a call matching `pattern` ("Skill", "Skill:mode", or a spelled call) follows."""
    for call in downstream:
        skill = call.split("(", 1)[0]
        if pattern in (call, skill):
            return True
        if ":" in pattern:
            name, mode = pattern.split(":", 1)
            args = call[len(skill) + 1 : -1].replace(",", " ").replace("@", " ").split()
            if name == skill and mode in args:
                return True
    return False


def _family(name: str, raw: dict[str, Any]) -> Family:
    return Family(
        name=name,
        keywords=tuple(raw.get("keywords", ())),
        shapes=tuple(raw.get("shapes", ())),
        size=raw["size"],
        rigidity=raw["rigidity"],
        descriptions=dict(raw["keypoints"]),
        normals=dict(raw["normals"]),
    )


@cache
def load_knowledge(folder: Path = KNOWLEDGE_DIR) -> Knowledge:
    """Reads the knowledge files in `folder`.

    Raises:
        FillError: a file is missing or lacks a field (named in the message).
    """
    texts: dict[str, str] = {}
    parsed: dict[str, Any] = {}
    for name in ("shape_families.yaml", "context_rules.yaml", "class_choice.yaml"):
        try:
            texts[name] = (folder / name).read_text(encoding="utf-8")
            parsed[name] = load_yaml(texts[name])  # strict: a key twice is refused
        except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
            raise FillError(f"offline agent knowledge {folder / name} is broken: "
                            f"{error}") from None
    shapes, rules, classes = (parsed[n] for n in texts)
    try:
        families = tuple(_family(n, f) for n, f in shapes["families"].items())
        return Knowledge(
            families=families,
            default=_family("default", shapes["default"]),
            part_grasp=dict(shapes["part_grasp"]),
            place_hint_words=frozenset(shapes["place_hint_words"]),
            normal_of_keypoint=dict(shapes["normal_of_keypoint"]),
            generic_keypoint=shapes["generic_keypoint"],
            rules=tuple(
                ContextRule(
                    id=r["id"],
                    skill=r["when"]["skill"],
                    mode=r["when"].get("mode"),
                    downstream=tuple(r["when"].get("downstream", ())),
                    target_is_held=bool(r["when"].get("target_is_held", False)),
                    contract=dict(r["contract"]),
                    defaults=dict(r.get("defaults", {})),
                    why=" ".join(r["why"].split()),
                )
                for r in rules["rules"]
            ),
            classes=classes,
            digest=content_hash(texts),
        )
    except (KeyError, TypeError) as error:
        raise FillError(f"offline agent knowledge in {folder} is broken: {error!r}") from None
