"""The skill library (the paper's SkillGraph G): checked schemas and decomposition rules.

These are the records every later stage reads: the planner (verbs, rules), the
agents (the `?` slots), perception (contracts) and the compiler (stages and
class tables). They are built only by `maniskill.dsl.checker`, so every name in
them is known to resolve. Lengths are in metres and angles in degrees.
"""

import difflib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field

from maniskill.dsl.source_pos import NOWHERE, SourcePos
from maniskill.exceptions import DslError


@dataclass(frozen=True)
class Blank:
    """A `?` slot that an agent fills per skill-object pair."""

    def __str__(self) -> str:
        return "?"


BLANK = Blank()


@dataclass(frozen=True)
class SymbolArg:
    """A symbolic primitive argument, e.g. `grasp_frame(grasp_left, grasp_right)`."""

    name: str
    keypoints: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.keypoints)})" if self.keypoints else self.name


@dataclass(frozen=True)
class QuantityArg:
    """A quantity argument in SI-like units: `m` for lengths, `deg` for angles."""

    value: float
    unit: str

    def __str__(self) -> str:
        return f"{self.value:g} {self.unit}"


PrimitiveArgValue = SymbolArg | QuantityArg | Blank


@dataclass(frozen=True)
class Predicate:
    """A condition name with its parameters, its meaning in words, and its symbolic meaning
    over the execution state: `symbolic` is `holds`, `pins` or `sensed`, `subject` the
    parameter it is about (or `nothing` for `holds(nothing)`; None for `sensed`)."""

    name: str
    params: tuple[str, ...]
    meaning: str
    symbolic: str = "sensed"
    subject: str | None = None

    @property
    def is_symbolic(self) -> bool:
        """Whether the execution state decides it (not only sensors)."""
        return self.symbolic != "sensed"

    def definition(self) -> str:
        """`holds(object)`, `holds(nothing)`, `sensed`: as written after `=`."""
        return self.symbolic if self.subject is None else f"{self.symbolic}({self.subject})"


@dataclass(frozen=True)
class OffsetClass:
    """An offset-distance class: `fraction` x the scale reference, within [floor, ceiling] [m]."""

    name: str
    fraction: tuple[float, float]
    floor_m: float
    ceiling_m: float


@dataclass(frozen=True)
class ToleranceClass:
    """A reaching-tolerance class: position [m] and orientation [deg] ranges."""

    name: str
    position_m: tuple[float, float]
    orientation_deg: tuple[float, float]


@dataclass(frozen=True)
class RoleDef:
    """An argument role (`held`, `target`), possibly optional."""

    name: str
    optional: bool = False


@dataclass(frozen=True)
class ConditionDef:
    """A pre- or post-condition: a predicate over the skill's roles; `mode`: of that mode
    of the skill only (None: of every mode)."""

    predicate: str
    args: tuple[str, ...]
    negated: bool = False
    mode: str | None = None

    def __str__(self) -> str:
        text = f"{self.predicate}({', '.join(self.args)})"
        text = f"not {text}" if self.negated else text
        return text if self.mode is None else f"{text} when {self.mode}"

    def applies(self, mode: str | None) -> bool:
        """Whether it is a condition of a call in `mode`."""
        return self.mode is None or self.mode == mode


@dataclass(frozen=True)
class ScaleRef:
    """The object dimension an offset is normalised by, e.g. `held.height`."""

    role: str
    dimension: str

    def __str__(self) -> str:
        return f"{self.role}.{self.dimension}"


@dataclass(frozen=True)
class StageDef:
    """One motion stage of an atomic skill's template.

    `offset_class` is None when the stage moves by no offset (no `offset:` field). `touches`
    is what the arm is in contact with from this stage on (a role, `nothing`), None when
    the stage does not change it; with `gripper` it is the stage's effect on the state.
    """

    name: str
    mode: str | None
    primitive: str
    args: tuple[tuple[str, PrimitiveArgValue], ...]
    offset_class: str | Blank | None
    scale: ScaleRef | None
    tolerance: str | Blank
    gripper: str
    pos: SourcePos = field(default=NOWHERE, compare=False, repr=False)
    touches: str | None = None
    #: The point of the hand the stage's poses place (`vocabulary.CONTACT_POINTS`).
    point: str = "tool_center"

    def arg(self, name: str) -> PrimitiveArgValue | None:
        """The value of primitive parameter `name`, or None."""
        return dict(self.args).get(name)


@dataclass(frozen=True)
class KeypointDef:
    """A keypoint the contract requests: its label, the object it lies on, and
    where (a human-fixed description or a blank for the contract agent)."""

    label: str
    role: str
    description: str | Blank


@dataclass(frozen=True)
class NormalDef:
    """The surface-normal constraint: `upright`, `horizontal`, `none`, `range`
    (then `range_deg` from `reference`), or a blank for the contract agent."""

    constraint: str | Blank
    tolerance_deg: float | None = None
    range_deg: tuple[float, float] | None = None
    reference: str | None = None


@dataclass(frozen=True)
class ContractDef:
    """The contract schema of one atomic skill."""

    skill: str
    keypoints: tuple[KeypointDef, ...]
    normal: NormalDef

    def keypoint(self, label: str) -> KeypointDef | None:
        """The keypoint labelled `label`, or None."""
        return next((k for k in self.keypoints if k.label == label), None)


@dataclass(frozen=True)
class NeedDef:
    """What atomic skill `skill` (in `mode`; None: any) needs of the grasp that establishes
    contact with its `role`'s object before it in a rule, and `why`: the grasp's contract
    `normal` (None: no need; "range" with `range_deg` from `reference`, as a contract's)
    and keypoint descriptions, `part` the default part name for `{part_name}`. Descriptions
    may use {object}, {target}, {part} and {part_name}."""

    skill: str
    name: str
    mode: str | None
    role: str
    why: str
    normal: str | None = None
    keypoints: tuple[tuple[str, str], ...] = ()
    part: str | None = None
    pos: SourcePos = field(default=NOWHERE, compare=False, repr=False)
    range_deg: tuple[float, float] | None = None
    reference: str | None = None

    def source(self) -> str:
        """`Rotate.side_grasp (rotate.skill:13)`: where it is declared (the file's name
        only, so that artifacts say the same on every machine)."""
        return f"{self.skill}.{self.name} ({self.pos.path.rsplit('/', 1)[-1]}:{self.pos.line})"

    def normal_said(self) -> str | None:
        """The normal asked for as the DSL writes it: `horizontal`, `25 .. 35 deg from
        world_z` (None: none asked for)."""
        if self.range_deg is not None:
            low, high = self.range_deg
            return f"{low:g} .. {high:g} deg from {self.reference}"
        return self.normal

    def as_dict(self) -> dict[str, object]:
        """As plain data (fill requests hash it; prompts show it)."""
        data: dict[str, object] = {
            "skill": self.skill, "name": self.name, "mode": self.mode, "role": self.role,
            "why": self.why, "normal": self.normal, "keypoints": dict(self.keypoints),
            "part": self.part}
        if self.range_deg is not None:
            data.update(range_deg=list(self.range_deg), reference=self.reference)
        return data


@dataclass(frozen=True)
class AtomicSkillDef:
    """An atomic skill: its schema (stages, conditions) and its contract schema."""

    name: str
    roles: tuple[RoleDef, ...]
    contact: str
    arms: str
    modes: tuple[str, ...]
    verbs: tuple[str, ...]
    pre: tuple[ConditionDef, ...]
    post: tuple[ConditionDef, ...]
    stages: tuple[StageDef, ...]
    contract: ContractDef
    needs: tuple[NeedDef, ...] = ()

    def stages_for(self, mode: str | None) -> tuple[StageDef, ...]:
        """The stages that run in `mode` (stages without `when` run in every mode)."""
        return tuple(s for s in self.stages if s.mode is None or s.mode == mode)

    def slots(self) -> tuple[str, ...]:
        """Dotted paths of every `?` slot an agent fills, in a stable order."""
        paths: list[str] = []
        for k in self.contract.keypoints:
            if isinstance(k.description, Blank):
                paths.append(f"contract.keypoints.{k.label}.description")
        if isinstance(self.contract.normal.constraint, Blank):
            paths.append("contract.normal")
        for s in self.stages:
            if isinstance(s.offset_class, Blank):
                paths.append(f"template.stages.{s.name}.offset")
            if isinstance(s.tolerance, Blank):
                paths.append(f"template.stages.{s.name}.tolerance")
            for name, value in s.args:
                if isinstance(value, Blank):
                    paths.append(f"template.stages.{s.name}.params.{name}")
        return tuple(paths)


@dataclass(frozen=True)
class CallDef:
    """A call in a rule: the callee, which caller role feeds each callee role, its mode."""

    skill: str
    bindings: tuple[tuple[str, str], ...]
    mode: str | None = None

    def __str__(self) -> str:
        """In rule syntax: `MoveTo(held, @above target)`, `MoveTo(held, @lift)`."""
        args = [caller for _, caller in self.bindings]
        if self.mode is not None:
            # A mode with a role (`@above target`) when the target follows another role.
            if dict(self.bindings).get("target") is not None and len(args) > 1:
                args[-1] = f"@{self.mode} {args[-1]}"
            else:
                args.append(f"@{self.mode}")
        return f"{self.skill}({', '.join(args)})"


@dataclass(frozen=True)
class MetaSkillDef:
    """A meta skill: a decomposition rule, its verbs, its expansion into atomic calls, and
    how many arms it may use (`single`: one arm does every call; `dual`: both)."""

    name: str
    roles: tuple[RoleDef, ...]
    verbs: tuple[str, ...]
    body: tuple[CallDef, ...]
    atomic: tuple[CallDef, ...]
    arms: str = "single"


def unknown_name(kind: str, name: str, known: list[str] | tuple[str, ...], owner: str = "") -> str:
    """`unknown skill 'Grap' (did you mean 'Grasp'?); known: Grasp, MoveTo`.

    `owner` follows the name: `unknown mode 'up' of 'MoveTo'; known: lift, above`.
    """
    close = difflib.get_close_matches(name, list(known), n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    listed = ", ".join(known) if known else "none declared"
    of = f" {owner}" if owner else ""
    return f"unknown {kind} {name!r}{of}{hint}; known: {listed}"


class UnknownSkill(DslError):
    """A skill name the library does not define."""

    def __init__(self, name: str, known: list[str]) -> None:
        self.name = name
        self.known = known
        super().__init__(unknown_name("skill", name, known))


@dataclass(frozen=True)
class SkillLibrary:
    """The checked library: all names resolved, every atomic skill with its contract."""

    predicates: Mapping[str, Predicate]
    offset_classes: Mapping[str, OffsetClass]
    tolerance_classes: Mapping[str, ToleranceClass]
    atomic: Mapping[str, AtomicSkillDef]
    meta: Mapping[str, MetaSkillDef]
    sources: tuple[str, ...] = ()

    def skill_names(self) -> list[str]:
        """Every skill name, atomic then meta, each sorted."""
        return sorted(self.atomic) + sorted(self.meta)

    def atomic_skill(self, name: str) -> AtomicSkillDef:
        """The atomic skill `name`.

        Raises:
            UnknownSkill: no atomic skill of that name (the message lists them).
        """
        if name not in self.atomic:
            raise UnknownSkill(name, sorted(self.atomic))
        return self.atomic[name]

    def needs_before(self, meta: str, index: int) -> tuple[NeedDef, ...]:
        """What the later steps of rule `meta` declare they need of its step `index`, when
        that step establishes contact (a grasp): the needs of each later step on the same
        object, in its mode, up to the step that lets the object go; in step order."""
        steps = self.meta[meta].atomic
        skill = self.atomic[steps[index].skill]
        if skill.contact != "establish" or not skill.roles:
            return ()
        taken = dict(steps[index].bindings).get(skill.roles[0].name)
        found: list[NeedDef] = []
        for later in steps[index + 1 :]:
            callee = self.atomic[later.skill]
            bindings = dict(later.bindings)
            found.extend(n for n in callee.needs
                         if n.mode in (None, later.mode) and bindings.get(n.role) == taken)
            if callee.contact == "terminate" and callee.roles and \
                    bindings.get(callee.roles[0].name) == taken:
                break
        return tuple(found)

    def expand(self, name: str) -> tuple[CallDef, ...]:
        """The atomic calls a skill runs, in the skill's own role names.

        Raises:
            UnknownSkill: no skill of that name.
        """
        if name in self.meta:
            return self.meta[name].atomic
        if name not in self.atomic:
            raise UnknownSkill(name, self.skill_names())
        skill = self.atomic[name]
        return (
            CallDef(
                skill.name,
                tuple((r.name, r.name) for r in skill.roles),
                skill.modes[0] if skill.modes else None,
            ),
        )

    def verbs(self) -> Iterator[tuple[str, str]]:
        """(verb phrase, skill name) for every verb of every skill."""
        for skill in self.atomic.values():
            for verb in skill.verbs:
                yield verb, skill.name
        for meta in self.meta.values():
            for verb in meta.verbs:
                yield verb, meta.name
