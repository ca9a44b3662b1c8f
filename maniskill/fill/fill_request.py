"""What a fill is asked for: one atomic skill, one object, its category and context.

The context is the paper's: the meta skill the step belongs to, its place in
it, the calls after it, and the call's hints. Ablation a2 (independent
generation) empties the meta-skill part of the context before any agent sees
it; agents never see the ablation itself.
"""

import re
from dataclasses import dataclass, replace
from typing import Any

from maniskill.artifacts.ablations import ABLATIONS
from maniskill.artifacts.hashing import content_hash
from maniskill.exceptions import FillError
from maniskill.library import NeedDef

#: The values kappa's size and rigidity may take (its shape is free text).
SIZES = ("small", "medium", "large")
RIGIDITIES = ("rigid", "deformable")


@dataclass(frozen=True)
class Kappa:
    """The paper's kappa(x): the human category of an object (each part optional)."""

    rigidity: str | None = None
    size: str | None = None
    shape: str | None = None

    @classmethod
    def parse(cls, text: str) -> "Kappa":
        """`rigidity=rigid,size=small,shape=cylinder` (any subset).

        Raises:
            FillError: an unknown key or a part without `=`.
        """
        values: dict[str, str] = {}
        for part in filter(None, (p.strip() for p in text.split(","))):
            key, sep, value = part.partition("=")
            if not sep or key.strip() not in ("rigidity", "size", "shape") or not value.strip():
                raise FillError(
                    f"bad kappa part {part!r}: write key=value with keys rigidity, size, shape"
                )
            values[key.strip()] = value.strip().lower()
        for key, allowed in (("size", SIZES), ("rigidity", RIGIDITIES)):
            if key in values and values[key] not in allowed:
                raise FillError(f"bad kappa {key} {values[key]!r}; known: {', '.join(allowed)}")
        return cls(**values)

    def as_dict(self) -> dict[str, str]:
        """The parts that are set."""
        return {k: v for k, v in vars(self).items() if v is not None}


@dataclass(frozen=True)
class FillRequest:
    """One skill-object pair in its context (see the module docstring)."""

    skill: str
    object: str
    target: str | None = None
    mode: str | None = None
    meta: str | None = None
    index: int | None = None
    downstream: tuple[str, ...] = ()
    hints: tuple[str, ...] = ()
    kappa: Kappa | None = None
    ablation: str = "none"
    # What the later steps of the meta skill declare they need of this one (joint
    # generation); it follows from the meta context, so it does not name the file.
    needs: tuple[NeedDef, ...] = ()

    def __post_init__(self) -> None:
        if self.ablation not in ABLATIONS:
            raise FillError(f"unknown ablation {self.ablation!r}; known: {', '.join(ABLATIONS)}")
        if not self.object.strip():
            raise FillError("the object name is empty")

    def seen_by_agents(self) -> "FillRequest":
        """The request as agents see it: a2 drops the meta-skill context."""
        if self.ablation == "a2":
            return replace(self, meta=None, index=None, downstream=(), needs=())
        return self

    def identity(self) -> dict[str, Any]:
        """Everything that makes one fill differ from another (names its file)."""
        return {
            "skill": self.skill,
            "object": self.object,
            "target": self.target,
            "mode": self.mode,
            "meta": self.meta,
            "index": self.index,
            "hints": list(self.hints),
            "ablation": self.ablation,
        }

    def file_name(self) -> str:
        """`<object-slug>--<context digest>.yaml`, unique per identity."""
        slug = re.sub(r"[^a-z0-9]+", "-", self.object.lower()).strip("-") or "object"
        digest = content_hash(self.identity()).removeprefix("sha256:")[:12]
        return f"{slug}--{digest}.yaml"
