"""The offline agent (the default): deterministic, no network, knowledge in data files.

It plays both of the paper's agents. The contract agent describes each blank
keypoint from the object's family (or the part the call names) and picks the
normal class, unless the later steps of the meta skill declare what they need of
this one (the skills' `need` declarations: joint generation; the request carries
them, and ablation a2 drops them) or a rule for the step's own skill and mode
applies. The skill agent picks each blank stage's offset and tolerance class from
the stage's primitive and place, the object's size and the filled contract.
See `maniskill/fill/knowledge/` for every rule it follows.
"""

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from maniskill.artifacts.hashing import content_hash
from maniskill.artifacts.skill_library_document import normal_data
from maniskill.dsl.primitive_catalog import PRIMITIVES, QUANTITY_BOUNDS
from maniskill.fill.agent import AgentAnswer
from maniskill.fill.fill_request import FillRequest
from maniskill.fill.offline_knowledge import Knowledge, ObjectFacts, follows, load_knowledge
from maniskill.library import AtomicSkillDef, Blank, NeedDef, SkillLibrary, StageDef


@dataclass
class OfflineAgent:
    """Deterministic contract and skill agents over `maniskill/fill/knowledge/`."""

    knowledge: Knowledge = field(default_factory=load_knowledge)
    name: str = "offline"
    model: str | None = None

    def prompt_digest(self, skill: AtomicSkillDef, request: FillRequest) -> str:
        """A hash of the knowledge and of everything about the request it reads."""
        return content_hash(
            {
                "knowledge": self.knowledge.digest,
                "skill": skill.name,
                "slots": list(skill.slots()),
                "request": {
                    **request.identity(),
                    "downstream": list(request.downstream),
                    "needs": [n.as_dict() for n in request.needs],
                    "kappa": request.kappa.as_dict() if request.kappa else None,
                },
            }
        )

    def _facts(self, request: FillRequest) -> ObjectFacts:
        return self.knowledge.object_facts(request.object, request.kappa)

    def fill_contract(self, skill: AtomicSkillDef, request: FillRequest) -> AgentAnswer:
        """Keypoint descriptions and the normal class for the blanks of `skill`'s contract."""
        facts = self._facts(request)
        target = self.knowledge.object_facts(request.target, None) if request.target else None
        rule = self.knowledge.matching_rule(skill.name, request)
        parts = self.knowledge.part_hints(request.hints)
        defaults = dict(rule.defaults) if rule else {}
        # What later steps need of this one; a later step's need overrides an earlier's.
        needed: dict[str, tuple[str, NeedDef]] = {}
        for need in request.needs:
            for label, text in need.keypoints:
                needed[label] = (text, need)
            if need.normal is not None:
                needed["normal"] = (need.normal, need)
            if need.part is not None:
                defaults["part_name"] = need.part
        words = {
            "object": request.object,
            "target": request.target or "target",
            "part": f"{request.object}'s {parts[0]}" if parts else request.object,
            "part_name": parts[0] if parts else defaults.get("part_name", "part"),
        }
        notes = [f"object {request.object!r}: family {facts.family.name} ({facts.source})"]
        if rule is not None:
            notes.append(f"rule {rule.id}: {rule.why}")
        for need in dict.fromkeys(n for _, n in needed.values()):
            fields = [k for k, (_, n) in needed.items() if n is need]
            notes.append(f"need {need.source()} decided {', '.join(fields)}: {need.why}")
        # The request's object fills the skill's first role (held, or target for Press).
        acts_on = skill.roles[0].name if skill.roles else "held"
        keypoints: dict[str, Any] = {}
        for kp in skill.contract.keypoints:
            if not isinstance(kp.description, Blank):
                description = kp.description
            else:
                on_object = kp.role == acts_on
                family = (
                    facts.family
                    if on_object
                    else (target.family if target else self.knowledge.default)
                )
                template = (
                    (needed[kp.label][0] if kp.label in needed and on_object else None)
                    or (rule.contract.get(kp.label) if rule else None)
                    or (
                        self.knowledge.part_grasp.get(kp.label)
                        if parts and on_object
                        else None
                    )
                    or family.descriptions.get(kp.label)
                    or self.knowledge.generic_keypoint
                )
                # A point on the target is described by the target's own name.
                said = words if on_object or request.target is None else {
                    **words, "object": request.target, "part": request.target}
                description = template.format(label=kp.label.replace("_", " "), **said)
            keypoints[kp.label] = {"role": kp.role, "description": description}
        normal = skill.contract.normal
        if isinstance(normal.constraint, Blank):
            constraint = (
                (needed["normal"][0] if "normal" in needed else None)
                or (rule.contract.get("normal") if rule else None)
            ) or next(
                (
                    facts.family.normals[self.knowledge.normal_of_keypoint[k.label]]
                    for k in skill.contract.keypoints
                    if k.label in self.knowledge.normal_of_keypoint
                ),
                "none",
            )
            filled_normal: dict[str, Any] = {"constraint": constraint}
            if constraint != "none":
                filled_normal["tolerance_deg"] = normal.tolerance_deg
            asked = needed["normal"][1] if "normal" in needed else None
            if constraint == "range" and asked is not None and asked.range_deg is not None:
                filled_normal["range_deg"] = list(asked.range_deg)
                filled_normal["reference"] = asked.reference
        else:
            filled_normal = normal_data(normal)
        return AgentAnswer(
            {"keypoints": keypoints, "normal": filled_normal},
            tokens=0,
            notes=tuple(notes),
            facts={"kappa_source": facts.source, "family": facts.family.name},
        )

    def fill_skill(
        self,
        skill: AtomicSkillDef,
        contract: dict[str, Any],
        request: FillRequest,
        library: SkillLibrary,
    ) -> AgentAnswer:
        """Offset and tolerance classes (and blank parameters) for `skill`'s stages."""
        choice = self.knowledge.classes
        facts = self._facts(request)
        size, rigidity = facts.size, facts.rigidity
        normal = str(contract.get("normal", {}).get("constraint", "none"))
        groups = Counter((s.primitive, s.mode) for s in skill.stages)
        seen: Counter[tuple[str, str | None]] = Counter()
        stages: dict[str, Any] = {}
        for stage in skill.stages:
            key = (stage.primitive, stage.mode)
            seen[key] += 1
            place = (
                "only"
                if groups[key] == 1
                else "first"
                if seen[key] == 1
                else "last"
                if seen[key] == groups[key]
                else "first"
            )
            offset = self._offset(stage, place, size, normal, choice, request.downstream,
                                  rigidity)
            tolerance: str
            if isinstance(stage.tolerance, Blank):
                tolerance = (
                    choice["tolerance_by_offset"][offset]
                    if offset is not None
                    else choice["tolerance_without_offset"]
                )
            else:
                tolerance = stage.tolerance
            filled: dict[str, Any] = {"offset": offset, "tolerance": tolerance}
            params = self._params(stage, size, choice)
            if params:
                filled["params"] = params
            stages[stage.name] = filled
        notes = (f"size {size}; contract normal {normal}",)
        return AgentAnswer({"stages": stages}, tokens=0, notes=notes)

    @staticmethod
    def _offset(
        stage: StageDef, place: str, size: str, normal: str, choice: dict[str, Any],
        downstream: tuple[str, ...] = (), rigidity: str = "rigid",
    ) -> str | None:
        if stage.offset_class is None:
            return None
        if not isinstance(stage.offset_class, Blank):
            return stage.offset_class
        by_place = choice["offsets"].get(stage.primitive, {})
        offset = str(by_place.get(place) or by_place.get("only") or "medium")
        offset = (
            choice.get("contract_shift", {})
            .get(normal, {})
            .get(stage.primitive, {})
            .get(offset, offset)
        )
        for pattern, shift in choice.get("downstream_shift", {}).items():
            if follows(pattern, downstream):
                offset = str(shift.get(stage.primitive, {}).get(offset, offset))
        offset = str(choice.get("size_shift", {}).get(size, {}).get(offset, offset))
        offset = str(choice.get("mode_shift", {}).get(stage.mode, {})
                     .get(stage.primitive, {}).get(offset, offset))
        return str(choice.get("rigidity_shift", {}).get(rigidity, {})
                   .get(stage.primitive, {}).get(offset, offset))

    @staticmethod
    def _params(stage: StageDef, size: str, choice: dict[str, Any]) -> dict[str, Any]:
        params: dict[str, Any] = {}
        for name, value in stage.args:
            if not isinstance(value, Blank):
                continue
            kind = PRIMITIVES[stage.primitive].param(name)
            assert kind is not None, (stage.name, name)
            chosen = choice["params"][kind.value]
            if kind in QUANTITY_BOUNDS:
                _, _, unit = QUANTITY_BOUNDS[kind]
                amount = chosen[size] if isinstance(chosen, dict) else chosen
                params[name] = {"value": float(amount), "unit": unit}
            else:
                params[name] = str(chosen)
        return params
