"""The closed set of stage primitives the compiler implements, and their parameters.

A stage names one primitive; the primitive's parameters take symbols from a
closed list per kind (an anchor, a direction, an axis, a pivot) or quantities
(a length, an angle). Symbols such as `keypoint(press_point)` name keypoints of
the skill's own contract; the checker verifies that they exist.
"""

from dataclasses import dataclass
from enum import Enum


class ParamKind(Enum):
    """What a primitive parameter holds."""

    ANCHOR = "anchor"
    DIRECTION = "direction"
    AXIS = "axis"
    PIVOT = "pivot"
    LENGTH = "length"
    ANGLE = "angle"


@dataclass(frozen=True)
class SymbolForm:
    """One admissible symbol: its name, how many keypoint labels it takes, and
    whether it needs the skill to have a target role."""

    name: str
    keypoints: int = 0
    needs_target: bool = False
    meaning: str = ""

    def spelled(self, labels: tuple[str, ...] = ()) -> str:
        """The symbol as written, e.g. `keypoint(press_point)`."""
        return f"{self.name}({', '.join(labels)})" if self.keypoints else self.name


#: The symbols of each symbolic parameter kind.
SYMBOLS: dict[ParamKind, tuple[SymbolForm, ...]] = {
    ParamKind.ANCHOR: (
        SymbolForm("current", meaning="the tool pose when the stage starts"),
        SymbolForm("grasp_frame", 2, meaning="the 6-DoF tool pose between two contact keypoints"),
        SymbolForm("keypoint", 1, meaning="a contract keypoint, oriented by its surface normal"),
        SymbolForm("target_top", needs_target=True, meaning="the top of the target object"),
    ),
    ParamKind.DIRECTION: (
        SymbolForm(
            "approach",
            meaning="the tool's approach axis (its x) at the skill's most recent anchor (the "
            "pose of its last approach_along or move_to_anchor), or at the current pose when "
            "it has none (Release)",
        ),
        SymbolForm("world_up", meaning="+z of base_link"),
        SymbolForm("world_down", meaning="-z of base_link"),
        SymbolForm("toward_target", needs_target=True, meaning="horizontally toward the target"),
    ),
    ParamKind.AXIS: (
        SymbolForm("tool_approach", meaning="the gripper's approach axis"),
        SymbolForm("tool_closing", meaning="the axis along which the jaws close"),
        SymbolForm("world_z", meaning="+z of base_link"),
        SymbolForm(
            "across_target",
            needs_target=True,
            meaning="horizontal, perpendicular to the line from the held object to the target",
        ),
        SymbolForm("surface_normal", 1, meaning="the surface normal grounded at a keypoint"),
    ),
    ParamKind.PIVOT: (
        SymbolForm("tool_center", meaning="the tool-centre point between the fingertips"),
        SymbolForm("keypoint", 1, meaning="a contract keypoint"),
    ),
}

#: Admissible values of quantity kinds, in metres or degrees, and their units.
QUANTITY_BOUNDS: dict[ParamKind, tuple[float, float, str]] = {
    ParamKind.LENGTH: (0.0, 0.1, "m"),
    ParamKind.ANGLE: (-180.0, 180.0, "deg"),
}


class OffsetUse(Enum):
    """Whether a primitive moves by the stage's offset distance."""

    REQUIRED = "required"
    NONE = "none"


@dataclass(frozen=True)
class Primitive:
    """A stage primitive: its parameters (in order) and its use of the offset."""

    name: str
    params: tuple[tuple[str, ParamKind], ...]
    offset: OffsetUse
    meaning: str

    def param(self, name: str) -> ParamKind | None:
        """The kind of parameter `name`, or None if the primitive has none such."""
        return dict(self.params).get(name)


#: The stage primitives, by name.
PRIMITIVES: dict[str, Primitive] = {
    p.name: p
    for p in (
        Primitive(
            "approach_along",
            (("anchor", ParamKind.ANCHOR), ("direction", ParamKind.DIRECTION)),
            OffsetUse.REQUIRED,
            "stand off from the anchor by the offset, back against the direction",
        ),
        Primitive(
            "move_to_anchor",
            (("anchor", ParamKind.ANCHOR),),
            OffsetUse.NONE,
            "bring the tool exactly onto the anchor pose",
        ),
        Primitive(
            "lift",
            (("direction", ParamKind.DIRECTION),),
            OffsetUse.REQUIRED,
            "translate from the current pose along the direction by the offset",
        ),
        Primitive(
            "retract",
            (("direction", ParamKind.DIRECTION),),
            OffsetUse.REQUIRED,
            "translate from the current pose back against the direction by the offset",
        ),
        Primitive(
            "move_above_target",
            (("anchor", ParamKind.ANCHOR),),
            OffsetUse.REQUIRED,
            "carry the held object above the anchor, its lowest point the offset above it",
        ),
        Primitive(
            "lower_to_table",
            (),
            OffsetUse.REQUIRED,
            "lower the held object straight down until its lowest point is the offset above "
            "the table",
        ),
        Primitive(
            "rotate_about",
            (("axis", ParamKind.AXIS), ("angle", ParamKind.ANGLE), ("pivot", ParamKind.PIVOT)),
            OffsetUse.NONE,
            "rotate the tool by the angle about the axis through the pivot",
        ),
        Primitive(
            "press_along",
            (("direction", ParamKind.DIRECTION), ("depth", ParamKind.LENGTH)),
            OffsetUse.NONE,
            "push along the direction by the depth past first contact",
        ),
        Primitive(
            "hold",
            (),
            OffsetUse.NONE,
            "stay still (a stage for a gripper action or a dwell)",
        ),
    )
}
