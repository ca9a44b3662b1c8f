"""What the scene check takes and gives: its options, the stages in which contacts are
intended, and its report (the intended contacts met, the first real collision).

Intended contacts are allowed and named in the report:

- `grasp`: the gripper and fingers with the step's held object, in a plan that opens or
  closes the gripper, while the object stands free (before the close, after an open);
- `place`: the held object with its target from the place stages on (`IntendedContacts`;
  from the DSL: the last `move_above_target` stage and after);
- `press`: the gripper and fingers with the target in the press stages (every stage of a
  skill that has a `press_along` stage);
- `resting`: what the held object touches when the gripper takes it (or when the step
  starts with it in hand), until the two have separated by the margin.

A held object that the other arm pins (`held_pinned`: a cloth held down while this arm folds
its edge over it) is not carried as a box: only the pinched edge moves, a flap that bends
over what it meets, so the hand alone is checked once it has taken it.

The table is allowed to touch nothing.
"""

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedStep
from maniskill.library import SkillLibrary
from maniskill.robot.scene_geometry import ObstacleBox

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class SceneCheckOptions:
    """The safety `margin` [m], the objects' box `inflation` [m], the table slab's
    `table_thickness` [m] and its x range and y half width [m] in base_link, the sample
    spacing (`max_tool_step` [m], `max_joint_step` [rad]), the `clearance` [m] above the
    obstacles of an inserted waypoint, at most `max_replans` clearance insertions, and at
    most `reroutes` free moves planned around obstacles (`clear_path`), each within
    `reroute_checks` state checks (a count, not a time: the same answer on any machine)."""

    margin: float = 0.005
    inflation: float = 0.005
    table_thickness: float = 0.05
    table_x: tuple[float, float] = (0.20, 0.85)
    table_half_width: float = 0.60
    max_tool_step: float = 0.01
    max_joint_step: float = 0.05
    clearance: float = 0.05
    max_replans: int = 2
    reroutes: int = 2
    reroute_checks: int = 4000


@dataclass(frozen=True)
class IntendedContacts:
    """The stages in which the held object may touch the target (`place_stages`), the
    gripper may touch the target (`press_stages`), and the fingers may come within the
    margin of the table without touching it (`touch_stages`: a fingertip grasp); whether
    the other arm pins the held object (`held_pinned`)."""

    place_stages: frozenset[str] = frozenset()
    press_stages: frozenset[str] = frozenset()
    touch_stages: frozenset[str] = frozenset()
    held_pinned: bool = False


@dataclass(frozen=True)
class AllowedContact:
    """An intended contact found along the path: who touched what, why it is allowed
    (`grasp`, `place`, `press`, `resting`, `touch`), at which sample first and how close [m]."""

    link: str
    obstacle: str
    reason: str
    sample: int
    distance: float


@dataclass(frozen=True)
class SceneCollision:
    """The first real collision along a path: link, obstacle, sample, stage, distance [m],
    the index of the plan waypoint being moved to (None: not known), the arm's joints there
    and the path segment (None: not known)."""

    link: str
    obstacle: str
    sample: int
    stage: str
    distance: float
    waypoint: int | None
    configuration: Vector | None = None  # the arm's joints there [rad]
    segment: int | None = None  # the index of the path segment it lies on


@dataclass(frozen=True)
class SceneReport:
    """What the check did: the samples checked, the intended contacts met, the obstacles
    (boxes, table included) and the first real collision (None: the path is clear)."""

    samples: int
    allowed: tuple[AllowedContact, ...]
    obstacles: tuple[ObstacleBox, ...]
    collision: SceneCollision | None


def intended_contacts(library: SkillLibrary, step: GroundedStep,
                      pinning: Mapping[str, str] | None = None) -> IntendedContacts:
    """The intended-contact stages of `step`'s skill, from its DSL primitives: place from the
    last `move_above_target` stage on, press in every stage of a skill with a `press_along`
    stage (its approach stops close above the target); and whether an arm of `pinning`
    (arm → object) pins the step's held object.

    Raises:
        UnknownSkill: the library has no such atomic skill.
    """
    stages = library.atomic_skill(step.skill).stages_for(step.mode)
    names = [s.name for s in stages]
    above = [i for i, s in enumerate(stages) if s.primitive == "move_above_target"]
    place = frozenset(names[above[-1] :]) if above else frozenset()
    pressing = any(s.primitive == "press_along" for s in stages)
    press = set(names) if pressing else set()
    pinned = step.held is not None and step.held.name in (pinning or {}).values()
    return IntendedContacts(place, frozenset(press), held_pinned=pinned)


def held_at_start(step: GroundedStep, plan_arm: str, actions: list[str]) -> bool:
    """Whether `plan_arm` has the step's held object where the path starts: listed as held
    by it, or never taken on the way (no `close` among `actions`)."""
    if step.held is None:
        return False
    if any(h.arm == plan_arm and h.object == step.held.name for h in step.holding):
        return True
    return "close" not in actions
