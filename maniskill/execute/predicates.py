"""The predicates pre- and post-conditions name, evaluated from what a robot can know: Φ
(what each arm holds and touches, its measured opening and finger effort, the objects' last
grounding), the measured joints, and reachability by IK. None reads the simulator.

A predicate whose DSL meaning is symbolic is evaluated by that meaning (`holds(x)`,
`holds(nothing)`, `pins(x)`: skills/predicates.skill), the same one `msf check` runs rules
through, with the sensors' evidence for `holds`; a `sensed` one by its implementation here,
by name. `check_implemented(library)` refuses, at start-up, a library with a predicate
neither covers; `evaluate(condition, predicate, ...)` gives a condition's value with its
evidence.
"""

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import Delaunay, QhullError, cKDTree

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.exceptions import DslError
from maniskill.execute.execution_state import ExecutionState
from maniskill.library import ConditionDef, Predicate, SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]

#: holding: the fingers stopped no further than this [m] from the grasp's contact width...
WIDTH_TOLERANCE = 0.012
#: ... not shut (an empty gripper closes to 0) ...
SHUT = 0.002
#: ... and squeeze with at least this fraction of the fingers' force cap.
EFFORT_FRACTION = 0.5
#: lifted: the lowest point this far [m] above the table and clear of other objects.
CLEARANCE = 0.01
#: rotated: the wrist within this [rad] of the turn the step planned.
TURN_TOLERANCE = 0.1
#: pressed: the fingertips went at least this far [m] past the grounded surface.
PRESS_DEPTH = 0.001
#: reachable: how close [m] an arm's tool must come to the object's top centre.
REACH_TOLERANCE = 0.02
#: ... and how far [rad] its approach may tilt from straight down.
REACH_TILT = 0.5
#: Predicates whose truth depends on the torso posture held (what the arms reach from it):
#: one false before a call may hold after the torso moves (`execute/torso_keeper.py`).
POSTURE_BOUND = frozenset({"reachable"})
#: A tool pointing down: its approach axis (x) along -z, closing (y) along +y.
_DOWNWARD = np.column_stack([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


@dataclass(frozen=True, eq=False)
class PredicateContext:
    """What a predicate may read: Φ, the acting `arm` (None before one is chosen), the
    robot model, the fingers' force cap [N], the table's height [m], and, after a step ran,
    the joints it planned to end at and the fingertip positions measured while it ran (N x 3)."""

    state: ExecutionState
    arm: str | None
    model: RobotModel
    finger_force: float
    table_height: float
    planned_end: Vector | None = None
    fingertip_path: Vector | None = field(default=None, repr=False)


@dataclass(frozen=True)
class ConditionValue:
    """A condition as written (`not holding(red_lego)`), its value and why;
    `posture_bound`: another torso posture may change its value (`POSTURE_BOUND`)."""

    condition: str
    value: bool
    evidence: str
    posture_bound: bool = False

    def as_dict(self) -> dict[str, object]:
        """For the trace."""
        return {"condition": self.condition, "value": self.value, "evidence": self.evidence}


Verdict = tuple[bool, str]
Implementation = Callable[..., Verdict]


def _arms(ctx: PredicateContext) -> tuple[str, ...]:
    return (ctx.arm,) if ctx.arm is not None else ARM_SIDES


def gripper_free(ctx: PredicateContext) -> Verdict:
    """The acting arm (before one is chosen: some arm) holds nothing."""
    free = [a for a in _arms(ctx) if ctx.state.arms[a].holds is None]
    if free:
        return True, f"the {' and '.join(free)} gripper holds nothing"
    held = {a: ctx.state.arms[a].holds for a in _arms(ctx)}
    return False, "; ".join(f"the {a} gripper holds '{h}'" for a, h in held.items())


def holds(ctx: PredicateContext, ident: str | None) -> Verdict:
    """`holds(x)`: the fingers are closed on x (`holding`); `holds(nothing)`: the arm holds
    nothing (`gripper_free`)."""
    return gripper_free(ctx) if ident is None else holding(ctx, ident)


def pins(ctx: PredicateContext, ident: str) -> Verdict:
    """`pins(x)`: an arm that does not hold x is in contact with it (Φ's `touches`)."""
    pinning = [a for a, s in ctx.state.arms.items() if s.touches == ident and s.holds != ident]
    if pinning:
        return True, f"the {' and '.join(pinning)} arm presses '{ident}' in place"
    touching = {a: s.touches for a, s in ctx.state.arms.items() if s.touches}
    said = "; ".join(f"the {a} arm touches '{t}'" for a, t in touching.items())
    return False, f"no arm that does not hold '{ident}' touches it" + (f" ({said})"
                                                                        if said else "")


def visible(ctx: PredicateContext, ident: str) -> Verdict:
    """The object was grounded in the latest observation."""
    geometry = ctx.state.objects.get(ident)
    if geometry is None:
        return False, f"'{ident}' was not grounded"
    return True, f"'{ident}' grounded with {len(geometry.points)} points"


def reachable(ctx: PredicateContext, ident: str) -> Verdict:
    """A free arm's tool reaches the object's top centre, pointing down (IK within
    REACH_TOLERANCE and REACH_TILT)."""
    geometry = ctx.state.objects.get(ident)
    if geometry is None:
        return False, f"'{ident}' was not grounded"
    top = np.array([*geometry.centroid[:2], geometry.top])
    target = Pose("tcp", "base_link", top, _DOWNWARD)
    options = IKOptions(restarts=2, check_self_collision=False)
    free = [a for a in _arms(ctx) if ctx.state.arms[a].holds in (None, ident)]
    for arm in free:
        try:
            ArmIK(ctx.model, arm, options).solve(target, REACH_TOLERANCE, REACH_TILT,
                                                 ctx.state.q, refine=False)
        except IKFailed:
            continue
        return True, f"the {arm} arm reaches its top centre {np.round(top, 3).tolist()} m"
    return False, (f"no free arm ({', '.join(free) or 'none'}) reaches its top centre "
                   f"{np.round(top, 3).tolist()} m within {REACH_TOLERANCE * 1000:.0f} mm")


def holding(ctx: PredicateContext, ident: str) -> Verdict:
    """The arm Φ names has its fingers stopped at an opening consistent with the grasp's
    contact width, or with the grip width the compiler expected (within the tolerance of
    the range between them), squeezing."""
    arm = ctx.state.holder(ident)
    if arm is None:
        return False, f"no arm holds '{ident}'"
    state = ctx.state.arms[arm]
    width = state.contact_width if state.contact_width is not None else 0.0
    # Anywhere from the contacts' distance to where the compiler expected the pads to stop.
    grip = state.grip_width if state.grip_width is not None else width
    low, high = min(width, grip), max(width, grip)
    needed = EFFORT_FRACTION * ctx.finger_force
    widths = (f"contact width {width * 1000:.1f} mm" if abs(grip - width) < 5e-4 else
              f"contact width {width * 1000:.1f} mm, grip width {grip * 1000:.1f} mm")
    said = (f"the {arm} fingers at {state.opening * 1000:.1f} mm ({widths}), effort "
            f"{state.effort:.1f} N")
    if state.opening < SHUT:
        return False, said + ": closed on nothing"
    if not low - WIDTH_TOLERANCE <= state.opening <= high + WIDTH_TOLERANCE:
        return False, said + f": more than {WIDTH_TOLERANCE * 1000:.0f} mm from the width"
    if state.effort < needed:
        return False, said + f": under {needed:.1f} N"
    return True, said


def lifted(ctx: PredicateContext, ident: str) -> Verdict:
    """The object's lowest point is clear of the table and of every other object."""
    geometry = ctx.state.objects.get(ident)
    if geometry is None:
        return False, f"'{ident}' was not grounded"
    low = float(geometry.points[:, 2].min())
    said = f"its lowest point is {1000 * (low - ctx.table_height):.1f} mm above the table"
    if low < ctx.table_height + CLEARANCE:
        return False, said
    tree = cKDTree(geometry.points)
    for other, points in ctx.state.objects.items():
        if other != ident and float(tree.query(points.points)[0].min()) < CLEARANCE:
            return False, f"it is within {CLEARANCE * 1000:.0f} mm of '{other}'"
    return True, said


def above(ctx: PredicateContext, ident: str, target: str) -> Verdict:
    """The object's lowest point is over the target's opening: above its top, inside its
    footprint."""
    held, under = ctx.state.objects.get(ident), ctx.state.objects.get(target)
    if held is None or under is None:
        return False, f"'{ident if held is None else target}' was not grounded"
    low = held.points[np.argmin(held.points[:, 2])]
    try:
        inside = bool(Delaunay(under.points[:, :2]).find_simplex(low[:2]) >= 0)
    except QhullError:
        inside = False
    if low[2] <= under.top or not inside:
        return False, (f"its lowest point {np.round(low, 3).tolist()} m is not over "
                       f"'{target}' (top {under.top:.3f} m)")
    return True, f"its lowest point is {1000 * (low[2] - under.top):.0f} mm over '{target}'"


def rotated(ctx: PredicateContext, ident: str) -> Verdict:
    """The acting arm's joints ended within TURN_TOLERANCE of the turn the step planned."""
    if ctx.arm is None or ctx.planned_end is None:
        return False, "no turn was planned"
    indices = list(ctx.model.group_indices(f"{ctx.arm}_arm"))
    gap = float(np.max(np.abs(ctx.state.q[indices] - ctx.planned_end[indices])))
    said = f"the {ctx.arm} arm ended {gap:.3f} rad from the planned turn"
    return gap <= TURN_TOLERANCE, said


def pressed(ctx: PredicateContext, ident: str) -> Verdict:
    """The fingertips went in past the grounded surface (the object's top) while the step
    ran."""
    geometry = ctx.state.objects.get(ident)
    if geometry is None or ctx.fingertip_path is None or not len(ctx.fingertip_path):
        return False, "no press was measured"
    depth = geometry.top - float(np.min(ctx.fingertip_path[:, 2]))
    return depth >= PRESS_DEPTH, f"the fingertips went {depth * 1000:.1f} mm below its top"


#: The symbolic meanings, by the word the DSL writes after `=`.
MEANINGS: Mapping[str, Implementation] = {"holds": holds, "pins": pins}

#: The `sensed` predicates the runtime implements, by the name the DSL declares.
IMPLEMENTATIONS: Mapping[str, Implementation] = {
    "visible": visible,
    "reachable": reachable,
    "lifted": lifted,
    "above": above,
    "rotated": rotated,
    "pressed": pressed,
}


class UnimplementedPredicate(DslError):
    """A library that declares predicates the runtime does not implement."""

    def __init__(self, names: list[str]) -> None:
        self.names = names
        super().__init__(f"the library declares predicate(s) with no implementation: "
                         f"{', '.join(names)}; implemented: sensed "
                         f"{', '.join(sorted(IMPLEMENTATIONS))}; symbolic meanings "
                         f"{', '.join(sorted(MEANINGS))}")


def check_implemented(library: SkillLibrary) -> None:
    """Raises: UnimplementedPredicate: a declared predicate has no implementation."""
    def covered(name: str, predicate: Predicate) -> bool:
        if predicate.is_symbolic:
            return predicate.symbolic in MEANINGS
        return name in IMPLEMENTATIONS

    missing = sorted(n for n, p in library.predicates.items() if not covered(n, p))
    if missing:
        raise UnimplementedPredicate(missing)


def evaluate(condition: ConditionDef, predicate: Predicate, roles: Mapping[str, str | None],
             ctx: PredicateContext) -> ConditionValue:
    """`condition` (of `predicate`) with its roles bound to scene ids by `roles`."""
    objects = [roles.get(arg) or arg for arg in condition.args]
    if predicate.is_symbolic:
        subject = None
        if predicate.subject is not None and predicate.subject != "nothing":
            subject = objects[predicate.params.index(predicate.subject)]
        value, evidence = MEANINGS[predicate.symbolic](ctx, subject)
    else:
        value, evidence = IMPLEMENTATIONS[condition.predicate](ctx, *objects)
    if condition.negated:
        value = not value
    text = f"{condition.predicate}({', '.join(objects)})"
    return ConditionValue(f"not {text}" if condition.negated else text, value, evidence,
                          condition.predicate in POSTURE_BOUND)
