"""The closed word lists of the DSL: the values a field may take.

Everything an expert may vary lives in the sources; these lists are what the
compiler implements once, so a value outside them is an error that lists them.
"""

#: Argument roles of a skill (the paper's x^h and x^t).
ROLES = ("held", "target")

#: Contact modes of atomic skills (the paper's Table I).
CONTACT_MODES = ("none", "establish", "maintain", "terminate", "interaction")

#: How many arms a skill uses (an atomic skill), or may use (a rule).
ARM_USES = ("single", "dual")

#: Symbolic meanings of predicates over the execution state (`holds(x)`, `pins(x)`), and
#: `sensed` for those only sensors can tell.
PREDICATE_MEANINGS = ("holds", "pins", "sensed")

#: The subject of `holds(nothing)` and of `touches: nothing`.
NOTHING = "nothing"

#: Gripper actions, performed when a stage's motion ends.
GRIPPER_ACTIONS = ("open", "close", "keep")

#: The points of the hand a stage may place, the default first: the pads' centre (the
#: tool-centre point) or the pads' far ends (robot.yaml's `fingertips` frame).
CONTACT_POINTS = ("tool_center", "fingertips")

#: Object dimensions a stage's offset may be scaled by (see docs/dsl.md).
DIMENSIONS = ("height", "length", "width", "depth", "diameter")

#: Named surface-normal constraints; an angle range is written `a .. b deg from REF`.
NORMAL_NAMES = ("upright", "horizontal", "none")

#: What a normal's angle range may be measured from.
NORMAL_REFERENCES = ("world_z", "world_xy")

#: Units by kind.
LENGTH_UNITS = ("m", "cm", "mm")
ANGLE_UNITS = ("deg", "rad")

#: The header fields of an atomic skill, and which of them must be given.
SKILL_FIELDS = ("contact", "arms", "modes", "verbs", "pre", "post")
REQUIRED_SKILL_FIELDS = ("contact", "arms")

#: The fields of a stage, and which of them must be given.
STAGE_FIELDS = ("primitive", "offset", "tolerance", "gripper", "touches", "point")
REQUIRED_STAGE_FIELDS = ("primitive", "tolerance")
