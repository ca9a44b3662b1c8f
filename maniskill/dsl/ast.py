"""The syntax tree of skill and contract sources: small frozen records.

Every node keeps the `SourcePos` it was parsed from, but positions (and so
layout) never take part in equality: two sources that say the same thing in a
different layout give equal trees, which is what `parse(fmt(x)) == parse(x)`
and the library's schema hash rely on. Values keep the unit they were written
in; `Quantity.si` gives metres or degrees.
"""

from dataclasses import dataclass, field

from maniskill.dsl.source_pos import NOWHERE, SourcePos


def _pos() -> SourcePos:
    return field(default=NOWHERE, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True)
class Ident:
    """A name as written, with its position (for "unknown X" diagnostics)."""

    name: str
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Hole:
    """A `?` slot: left blank by the expert, filled per object by an agent."""

    pos: SourcePos = _pos()


#: Length units and their size in metres; angle units and their size in degrees.
LENGTH_UNITS: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001}
ANGLE_UNITS: dict[str, float] = {"deg": 1.0, "rad": 57.29577951308232}


@dataclass(frozen=True)
class Quantity:
    """A number with its unit as written, e.g. `5 cm` or `-120 deg`."""

    value: float
    unit: str
    pos: SourcePos = _pos()

    @property
    def si(self) -> float:
        """The value in metres (lengths) or degrees (angles).

        Raises:
            KeyError: the unit is neither a length nor an angle unit.
        """
        scale = LENGTH_UNITS.get(self.unit) or ANGLE_UNITS[self.unit]
        return self.value * scale


@dataclass(frozen=True)
class QuantityRange:
    """`low .. high unit`, e.g. `2 .. 5 mm`."""

    low: float
    high: float
    unit: str
    pos: SourcePos = _pos()

    @property
    def si(self) -> tuple[float, float]:
        """(low, high) in metres or degrees (see `Quantity.si`)."""
        return Quantity(self.low, self.unit).si, Quantity(self.high, self.unit).si


@dataclass(frozen=True)
class Comment:
    """A `#` comment, kept only so that `msf fmt` can put it back."""

    text: str
    pos: SourcePos = _pos()


# ---- predicates and class tables -------------------------------------------------


@dataclass(frozen=True)
class PredicateMeaning:
    """The symbolic meaning after `=`: `holds(object)`, `holds(nothing)`, `sensed`."""

    name: Ident
    arg: Ident | None
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class PredicateDecl:
    """`predicate name(params) "text" = meaning`: a condition, said in words and defined
    over the execution state (or `sensed`: only sensors can tell)."""

    name: Ident
    params: tuple[Ident, ...]
    meaning: str
    symbolic: PredicateMeaning | None = None
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class OffsetClass:
    """`offset class close = 0.15 .. 0.35 x, floor 1 cm, ceiling 5 cm`.

    The offset is the fraction range times the stage's scale reference,
    clamped to [floor, ceiling].
    """

    name: Ident
    fraction_low: float
    fraction_high: float
    floor: Quantity
    ceiling: Quantity
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class ToleranceClass:
    """`tolerance class precise = position 2 .. 5 mm, orientation 2 .. 5 deg`."""

    name: Ident
    position: QuantityRange
    orientation: QuantityRange
    pos: SourcePos = _pos()


# ---- atomic skills -------------------------------------------------------------


@dataclass(frozen=True)
class Role:
    """An argument role of a skill (`held`, `target`); `target?` is optional."""

    name: Ident
    optional: bool
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Condition:
    """A pre- or post-condition: `holding(held)`, `not holding(held)`, `pinned(held) when
    fold` (of one mode only)."""

    predicate: Ident
    args: tuple[Ident, ...]
    negated: bool
    mode: Ident | None = None
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Symbol:
    """A symbolic argument value: `world_up`, `keypoint(press_point)`."""

    name: Ident
    args: tuple[Ident, ...]
    pos: SourcePos = _pos()


ArgValue = Symbol | Quantity | Hole


@dataclass(frozen=True)
class PrimitiveArg:
    """`name: value` inside a primitive call."""

    name: Ident
    value: ArgValue
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class PrimitiveCall:
    """The stage primitive and its parameters, e.g. `lift(direction: world_up)`."""

    name: Ident
    args: tuple[PrimitiveArg, ...]
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class OffsetNone:
    """`offset: none`: parsed so that the checker can say to leave the field out (the one
    way to write a stage that moves by no offset), and `msf fmt` drops it."""

    pos: SourcePos = _pos()


@dataclass(frozen=True)
class ScaledOffset:
    """`offset: close of held.height` (or `? of held.height` for the skill agent)."""

    offset_class: Ident | Hole
    role: Ident
    dimension: Ident
    pos: SourcePos = _pos()


Offset = OffsetNone | ScaledOffset


@dataclass(frozen=True)
class StageField:
    """One `key: value` line of a stage, in source order (the checker reads these)."""

    key: str
    value: PrimitiveCall | Offset | Ident | Hole
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Stage:
    """A motion stage: `stage name [when mode] { fields }`."""

    name: Ident
    mode: Ident | None
    fields: tuple[StageField, ...]
    pos: SourcePos = _pos()
    end_pos: SourcePos = _pos()

    def get(self, key: str) -> StageField | None:
        """The first field named `key`, or None."""
        return next((f for f in self.fields if f.key == key), None)


@dataclass(frozen=True)
class SkillField:
    """One header line of an atomic skill (`contact:`, `verbs:`, `pre:` ...)."""

    key: str
    values: tuple[Ident | Condition | str, ...]
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class NeedItem:
    """One line of a need: `normal: horizontal` (or `normal: 25 .. 35 deg from world_z`),
    `keypoint grasp_left: "..."`, `part: "edge"`."""

    key: str
    name: Ident | None
    value: "Ident | str | RangeNormal"
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Need:
    """`need NAME [when MODE] on ROLE "why" { items }`: what the skill needs of the grasp
    that establishes contact with ROLE's object before it in a rule."""

    name: Ident
    mode: Ident | None
    role: Ident
    why: str
    items: tuple[NeedItem, ...]
    pos: SourcePos = _pos()
    end_pos: SourcePos = _pos()


@dataclass(frozen=True)
class AtomicSkill:
    """`atomic skill Name(roles) { fields needs-and-stages }`."""

    name: Ident
    roles: tuple[Role, ...]
    fields: tuple[SkillField, ...]
    stages: tuple[Stage, ...]
    pos: SourcePos = _pos()
    end_pos: SourcePos = _pos()
    needs: tuple[Need, ...] = ()

    def get(self, key: str) -> SkillField | None:
        """The first header field named `key`, or None."""
        return next((f for f in self.fields if f.key == key), None)


# ---- meta skills -------------------------------------------------------------------


@dataclass(frozen=True)
class CallArg:
    """An argument in a rule: a role (`held`), a mode (`@lift`) or both (`@above target`);
    `marked`: the first word carries the mode's `@` (syntax, not meaning: a mode written
    without it is reported, and `msf fmt` adds it, so it takes no part in equality)."""

    first: Ident
    second: Ident | None
    pos: SourcePos = _pos()
    marked: bool = field(default=False, compare=False)


@dataclass(frozen=True)
class Call:
    """`Skill(args)` on the right of a decomposition rule."""

    skill: Ident
    args: tuple[CallArg, ...]
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class MetaSkill:
    """`meta skill Name(roles) = A(...) -> B(...) [verbs: ...] [arms: ...]`."""

    name: Ident
    roles: tuple[Role, ...]
    body: tuple[Call, ...]
    verbs: tuple[str, ...]
    pos: SourcePos = _pos()
    verbs_pos: SourcePos = _pos()
    arms: Ident | None = None
    # Every field as written, repeats included (the checker reports a repeat; `verbs` and
    # `arms` above are the first of each).
    fields: tuple[SkillField, ...] = ()


# ---- contracts ---------------------------------------------------------------------


@dataclass(frozen=True)
class Keypoint:
    """`keypoint label on role: "description"` (or `?` for the contract agent)."""

    label: Ident
    role: Ident
    description: str | Hole
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class NamedNormal:
    """`upright`, `horizontal` or `none`."""

    name: Ident
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class RangeNormal:
    """`30 .. 60 deg from world_z`: an angle range to a world axis or plane."""

    angles: QuantityRange
    reference: Ident
    pos: SourcePos = _pos()


NormalSpec = NamedNormal | RangeNormal | Hole


@dataclass(frozen=True)
class NormalConstraint:
    """`normal: spec [tolerance q]`: the admissible surface orientation."""

    spec: NormalSpec
    tolerance: Quantity | None
    pos: SourcePos = _pos()


@dataclass(frozen=True)
class Contract:
    """`contract Skill { keypoints normal }`: what perception must ground."""

    skill: Ident
    keypoints: tuple[Keypoint, ...]
    normals: tuple[NormalConstraint, ...]
    pos: SourcePos = _pos()
    end_pos: SourcePos = _pos()


Declaration = PredicateDecl | OffsetClass | ToleranceClass | AtomicSkill | MetaSkill | Contract


@dataclass(frozen=True)
class SourceFile:
    """One parsed file: its declarations and comments, in source order."""

    path: str
    declarations: tuple[Declaration, ...]
    comments: tuple[Comment, ...] = ()
