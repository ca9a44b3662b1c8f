"""Fills one skill-object pair into a FilledSkill artifact, through a cache.

The cache key covers everything that can change a fill: the library's schema
hash, the object, kappa, the context the agents see (meta skill, index,
downstream calls, hints), the ablation, the agent and its model. A file whose
key matches is a hit: no agent is called and no tokens are spent. Otherwise
the contract agent and then the skill agent run, each answer is validated
against its part of the schema, and the artifact is written atomically.

A file in the way that fails validation (a hand edit, a library that changed)
is committed work: it is refused, never silently overwritten, unless a refill
is asked for (`refill=True`, `msf fill --refill`), which fills again whatever
is on disk.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.artifacts.filled_skill import load_filled, schema_errors, write_filled
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.artifacts.hashing import content_hash
from maniskill.artifacts.skill_library_document import API_VERSION, schema_hash
from maniskill.exceptions import ArtifactError, FillError
from maniskill.fill.agent import Agent
from maniskill.fill.fill_request import FillRequest
from maniskill.library import NeedDef, SkillLibrary, unknown_name

#: Where filled artifacts are kept in a project (committed, reviewed in git).
DEFAULT_ROOT = Path("skills/filled")


@dataclass(frozen=True)
class FillResult:
    """Where the artifact is, whether it came from the cache, and what it cost."""

    path: Path
    cache: str  # "hit" or "miss"
    tokens: dict[str, int]
    document: dict[str, Any]

    def as_dict(self) -> dict[str, Any]:
        """`{"path", "cache", "tokens"}` as `msf fill --json` prints it."""
        return {"path": str(self.path), "cache": self.cache, "tokens": self.tokens}


class ArtifactInTheWay(ArtifactError):
    """An artifact on disk that fails validation where a fill would write (`cause` says
    which file and field); it is left as it is."""

    def __init__(self, path: Path, cause: ArtifactError) -> None:
        self.path = path
        self.cause = cause
        super().__init__(
            f"{cause}\n{path} was not overwritten: fix it, or fill it again with msf fill --refill"
        )


@dataclass(frozen=True)
class _LibraryFacts:
    schema: dict[str, Any]
    schema_hash: str


def _facts(library: SkillLibrary) -> _LibraryFacts:
    return _LibraryFacts(filled_skill_schema(library), schema_hash(library))


def _check_request(request: FillRequest, library: SkillLibrary) -> None:
    if request.skill in library.meta:
        raise FillError(
            f"{request.skill!r} is a meta skill; a fill is of one atomic skill "
            f"({', '.join(sorted(library.atomic))}), in a meta skill's context with --in; "
            f"msf plan \"INSTRUCTION\" --fill fills every step of an instruction"
        )
    skill = library.atomic_skill(request.skill)
    if request.mode is not None and request.mode not in skill.modes:
        known = ", ".join(skill.modes) or "none"
        raise FillError(f"{skill.name} has no mode {request.mode!r}; its modes: {known}")
    if request.meta is not None:
        meta = library.meta.get(request.meta)
        if meta is None:
            raise FillError(unknown_name("meta skill", request.meta, list(library.meta)))
        steps = [c.skill for c in meta.atomic]
        if request.index is None or not 0 <= request.index < len(steps):
            raise FillError(f"{request.meta} has steps 0..{len(steps) - 1}; got {request.index}")
        if steps[request.index] != request.skill:
            raise FillError(
                f"step {request.index} of {request.meta} is {steps[request.index]}, "
                f"not {request.skill}"
            )


def _part(schema: dict[str, Any], name: str) -> dict[str, Any]:
    return {"$defs": schema["$defs"], **schema["$defs"][name]}


def fill(
    request: FillRequest,
    library: SkillLibrary,
    agent: Agent,
    root: Path = DEFAULT_ROOT,
    refill: bool = False,
) -> FillResult:
    """Fills `request` with `agent`, or reuses the artifact already on disk (`refill`: fill
    again and overwrite it, valid or not).

    Raises:
        UnknownSkill: the skill is not an atomic skill of the library.
        FillError: a bad request, or an agent answer that does not fit the schema.
        ArtifactInTheWay: without `refill`, the file on disk is unreadable or invalid.
    """
    _check_request(request, library)
    facts = _facts(library)
    skill = library.atomic[request.skill]
    seen = request.seen_by_agents()
    path = root / request.skill / request.file_name()
    key = content_hash(
        {
            "schema_hash": facts.schema_hash,
            "request": request.identity(),
            "downstream": list(seen.downstream),
            "kappa": request.kappa.as_dict() if request.kappa else None,
            "agent": agent.name,
            "model": agent.model,
        }
    )
    if path.exists() and not refill:
        try:
            existing = load_filled(path, facts.schema)
        except ArtifactError as error:
            raise ArtifactInTheWay(path, error) from None
        if existing["provenance"].get("cache_key") == key:
            return FillResult(path, "hit", {"contract": 0, "skill": 0}, existing)
    contract = agent.fill_contract(skill, seen)
    errors = schema_errors(contract.data, _part(facts.schema, f"{skill.name}.contract"))
    if errors:
        raise FillError(
            f"{agent.name} agent's contract for {skill.name} is invalid: {'; '.join(errors)}"
        )
    template = agent.fill_skill(skill, contract.data, seen, library)
    errors = schema_errors(template.data, _part(facts.schema, f"{skill.name}.template"))
    if errors:
        raise FillError(
            f"{agent.name} agent's template for {skill.name} is invalid: {'; '.join(errors)}"
        )
    tokens = {"contract": contract.tokens, "skill": template.tokens}
    provenance: dict[str, Any] = {
        "agent": agent.name,
        "model": agent.model,
        "schema_hash": facts.schema_hash,
        "prompt_hash": agent.prompt_digest(skill, seen),
        "cache_key": key,
        "tokens": tokens,
        "seed": None,
    }
    if "kappa_source" in contract.facts:
        provenance["kappa_source"] = contract.facts["kappa_source"]
    provenance["notes"] = [*contract.notes, *template.notes]
    provenance["warnings"] = []
    document = {
        "apiVersion": API_VERSION,
        "kind": "FilledSkill",
        "metadata": {
            "skill": request.skill,
            "object": request.object,
            "target": request.target,
            "mode": request.mode,
            "kappa": request.kappa.as_dict() if request.kappa else None,
            "context": {
                "meta": request.meta,
                "index": request.index,
                "downstream": list(request.downstream),
                "hints": list(request.hints),
            },
            "ablation": request.ablation,
        },
        "spec": {"contract": contract.data, "template": template.data},
        "provenance": provenance,
    }
    write_filled(path, document, facts.schema)
    return FillResult(path, "miss", tokens, document)


def request_for_step(
    library: SkillLibrary,
    skill: str,
    obj: str,
    *,
    meta: str | None = None,
    index: int | None = None,
    target: str | None = None,
    mode: str | None = None,
    hints: tuple[str, ...] = (),
    kappa: Any = None,
    ablation: str = "none",
) -> FillRequest:
    """A request for `skill` on `obj`, with the context of step `index` of `meta`.

    The mode and the downstream calls come from the meta skill's rule; without
    `index`, the first step of `meta` that is `skill`.

    Raises:
        FillError: `meta` is unknown or has no such step.
    """
    downstream: tuple[str, ...] = ()
    needs: tuple[NeedDef, ...] = ()
    if meta is not None:
        definition = library.meta.get(meta)
        if definition is None:
            raise FillError(unknown_name("meta skill", meta, list(library.meta)))
        steps = definition.atomic
        if index is None:
            index = next((i for i, s in enumerate(steps) if s.skill == skill), None)
            if index is None:
                raise FillError(
                    f"{meta} has no {skill} step; its steps: {', '.join(s.skill for s in steps)}"
                )
        if not 0 <= index < len(steps):
            raise FillError(f"{meta} has steps 0..{len(steps) - 1}; got {index}")
        if steps[index].skill != skill:
            raise FillError(f"step {index} of {meta} is {steps[index].skill}, not {skill}")
        mode = mode or steps[index].mode
        downstream = tuple(str(s) for s in steps[index + 1 :])
        needs = library.needs_before(meta, index)
    elif mode is None and skill in library.atomic and library.atomic[skill].modes:
        mode = library.atomic[skill].modes[0]
    return FillRequest(
        skill=skill,
        object=obj,
        target=target,
        mode=mode,
        meta=meta,
        index=index,
        downstream=downstream,
        hints=hints,
        kappa=kappa,
        ablation=ablation,
        needs=needs,
    )
