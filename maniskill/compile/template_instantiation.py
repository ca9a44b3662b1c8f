"""Template instantiation: a grounded step's filled template → Cartesian waypoints.

Each stage's primitive is implemented once here and driven only by the DSL
(its anchor, direction, axis, pivot, angle, depth) and the FilledSkill (its
offset and tolerance classes): nothing branches on a skill's name. Offsets and
tolerances are sampled from their class ranges with the run's seed.

Symbols mean what `maniskill/dsl/primitive_catalog.py` declares (`approach`: the tool's
approach axis at the skill's most recent anchor, or at the current pose without one).
"""

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from maniskill.compile.finger_clearance import (
    FINGERTIP_CLEARANCE_M,
    FingerClearance,
    gathered_width,
    pinches_along_surface,
)
from maniskill.compile.grasp_pose import grasp_pose
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.offsets import offset_range, sample_offset, sample_tolerance
from maniskill.compile.palm_clearance import PalmClearance
from maniskill.compile.waypoint import CartesianPlan, Waypoint
from maniskill.dsl.vocabulary import CONTACT_POINTS
from maniskill.exceptions import CompileError
from maniskill.library import QuantityArg, SkillLibrary, StageDef, SymbolArg
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]

#: The fingers pass over a target this much [m] beyond the scene check's clearance: a
#: placed pen's release found its fingers 1.2 mm lower than planned, a rope's settle over
#: the box 3.3 mm (the arm settling, the finger links' shapes past the pads; at 3 mm, five
#: of six rope layouts failed there, the fingers 4.7-4.8 mm from the box's wall).
FINGER_OVER_M = 0.006

#: A held object lies long under a grasp from above where its points within this radius
#: [m] of the contacts' midpoint in plan (the pads are 20 mm wide) are this many times as
#: spread along one axis as across it (a 7 mm cable: about 25; a 3 cm brick: about 1), from
#: at least this many points (`_square_to_lying`).
LYING_RADIUS_M = 0.015
LYING_RATIO = 4.0
LYING_MIN_POINTS = 10

#: A withdraw that rises at least this much per metre (its direction's z) may stop where the
#: fingers are clear of what they let go, if the arm's reach ends before its offset does.
MIN_WITHDRAW_RISE = 0.5

#: Extra opening [m] beyond the contacts' distance, so the fingers pass the object.
GRASP_OPENING_MARGIN_M = 0.02
#: How long the arm stays still at a gripper event [s].
GRIPPER_DWELL_S = 0.4
#: How long a `hold` stage stays still [s]: what runs out of a tipped cup has the time.
HOLD_DWELL_S = 1.0
#: A rotation is followed through waypoints at most this far apart [deg].
ROTATION_STEP_DEG = 15.0
#: A held object whose centre is this close to the target's (horizontally), or this far
#: inside the target's outline (a box's), is over it [m].
OVER_TARGET_M = 0.02
#: A tool approach with less than this much of it vertical is level: it tilts by turning
#: the wrist about it [1] (60 degrees or more from vertical).
LEVEL_APPROACH = 0.5
#: A tool approach with at least this much of it level, and not level, leans (10 degrees or
#: more from vertical) where its closing axis is level: it tilts about its closing axis,
#: toward the lean [1].
LEANING_APPROACH = 0.17
#: A closing axis with less than this much of it vertical is level [1] (within 6 degrees).
LEVEL_CLOSING = 0.1
#: How far [deg] a stage that only carries (lifts it, brings it over a target) may turn the
#: tool about the vertical: the held object's turn about the vertical matters to nothing the
#: carry is judged by, and the arm reaches higher with it. Bounded, so that a long object
#: stays near the line its place chose. Setting an object down on the table is not a carry:
#: it ends 1 cm over the table, at the scene check's clearance, where the solve's own slack
#: within the tolerance already decides (a lego set down turned came 5.0 mm from the table).
CARRY_YAW_DEG = 30.0
#: A leaning hold is carried over its target with its lean turned this far [deg] back
#: toward the robot from straight to the arm's side. The wrist then tips a cup held 30 deg
#: off vertical by 110 deg with at most 0.11 rad between its samples (0.22 straight to the
#: side, past the 0.25 that reads as a branch change where the grasp leans 26 deg):
#: `scripts/pour_lean_survey.py`, docs/compiler.md ("Pouring: what the wrist reaches").
LEAN_BACK_DEG = 10.0
#: A press stops its point this far [m] over the table: a thin object (a cloth, 6 mm thick)
#: is squeezed onto the table to half its thickness, not pushed through (stopped on the
#: table, the fingertips pressed a cloth's vertex with 61 N, and the table itself with 76 N
#: where they reached past the cloth's edge); `pressed` asks 1 mm.
PRESS_FLOOR_M = 0.003
#: A grasp's flips 0 and 1 are its two twins; a grasp whose approach leans by a range
#: (a rim pinch) also leans the other way across its closing axis, as flips 2 and 3. Which
#: side reaches depends on where the object stands: a cup beside the right shoulder is
#: reached leaning away from it, one in front of the robot leaning toward it.
OTHER_LEAN = 2
#: Contacts this close [m] on faces turned away from each other pinch a wall: the grasp
#: closes along their normals, not their own line (`_across_wall`).
THIN_WALL_M = 0.012
#: A settle keeps the held object over what lies within this [m] of its points in plan: a
#: free-floor spot keeps the footprint 2 mm from the walls, and the object sways in the
#: hand (at 6 mm a cup pinched by its rim swung into the box's wall on the way down and
#: tipped the box 3 cm, six_objects layout 5).
UNDER_M = 0.015
#: A target is a container where its points within `HOLLOW_R_M` of the place point in plan
#: all lie this far below its top [m] (a hollow under it; a cone's tip is its top).
HOLLOW_M = 0.015
HOLLOW_R_M = 0.005
#: An object already in the container this near the held object in plan [m] (the scene
#: check's boxes grown by 5 mm each and its 5 mm margin, and some) is cleared by its top.
BESIDE_M = 0.02
#: In a container, points up to this over the floor's lowest under the held object are its
#: floor (the rest are walls) [m].
FLOOR_STEP_M = 0.010
#: Fingers settling down to a container's rim keep this more over it than a carry's [m]:
#: at `FINGER_OVER_M` alone a bowl's settle brought a finger link 4.9 mm from the box's
#: inflated box, at 3 mm more the withdraw after it 4.2 mm (bowl layouts 16 and 4).
SETTLE_FINGER_EXTRA_M = 0.006
#: The primitives that only carry.
CARRY_PRIMITIVES = ("lift", "move_above_target")
#: Grounded points farther than this from base_link are not on the table [m].
MAX_REACH_M = 2.0


class GroundingInvalid(CompileError):
    """A grounded step whose values cannot be used (NaN, out of frame, zero length)."""

    def __init__(self, step: int, skill: str, what: str, value: object) -> None:
        self.step, self.skill, self.what, self.value = step, skill, what, value
        super().__init__(f"step {step} ({skill}): {what} is {value!r}")


def _check(step: GroundedStep) -> None:
    def points(name: str, values: Vector) -> None:
        if values.size and not np.isfinite(values).all():
            raise GroundingInvalid(
                step.index, step.skill, f"{name} has NaN or infinite values", "non-finite"
            )
        if values.size and float(np.abs(values).max()) > MAX_REACH_M:
            far = float(np.abs(values).max())
            raise GroundingInvalid(
                step.index,
                step.skill,
                f"{name} lies outside the robot's frame (beyond {MAX_REACH_M} m)",
                round(far, 3),
            )

    for k in step.keypoints:
        points(f"keypoint {k.label}", k.position)
        if k.normal is not None and not 0.5 < float(np.linalg.norm(k.normal)) < 1.5:
            raise GroundingInvalid(
                step.index,
                step.skill,
                f"the normal at {k.label} has length",
                round(float(np.linalg.norm(k.normal)), 6),
            )
    for geometry in (step.held, step.target, *step.obstacles):
        if geometry is not None:
            points(f"{geometry.name}'s points", geometry.points)


@dataclass
class _Cursor:
    """Where instantiating a template has got to: the tool's pose after the last stage and
    what later stages read of the ones before (the anchor, the grasp opening, ...)."""

    pose: Pose
    held_below: float = 0.0  # how far the held object reaches below the tool [m]
    fingers_below: float = 0.0  # how far the closed fingers reach below the tool [m]
    anchor: Pose | None = None
    last_primitive: str | None = None
    grasp_opening: float | None = None
    grasp_flip: int | None = None
    approach_origin: Vector | None = None  # where level approaches come from [m]
    touches_table: bool = False  # the grasp is a fingertip grasp of a flat object
    touch_stages: set[str] = field(default_factory=set)
    grip_width: float | None = None  # where the pads stop on the held object [m]
    least_offsets: bool = False  # offsets at their class's low end, not sampled
    point: Vector = field(default_factory=lambda: np.zeros(3))  # the stage's, in the tool
    tilt: tuple[Vector, Vector] | None = None  # the over-target tilt's axis and pivot
    start: Pose | None = None  # the tool's pose where the step starts
    rise: float = 0.0  # how far the last rotation's end was raised over its arc [m]
    opening: float | None = None  # how far the fingers are open where the step starts [m]
    released: bool = False  # the hand has let go of what it held (a Release's open)


def _rotation_toward(current: Vector, x_axis: Vector) -> Vector:
    """A rotation whose x is `x_axis`, keeping the current y as closely as possible."""
    x = x_axis / np.linalg.norm(x_axis)
    y = current[:, 1] - float(np.dot(current[:, 1], x)) * x
    if np.linalg.norm(y) < 1e-6:
        y = np.cross(x, [0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    y = y / np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


class TemplateInstantiator:
    """Turns grounded steps of one library into Cartesian plans."""

    def __init__(
        self,
        library: SkillLibrary,
        max_opening_m: float = 0.1,
        camera_side: Vector | None = None,
        fingers: FingerClearance | None = None,
        palm: PalmClearance | None = None,
        contact_points: Mapping[str, Vector] | None = None,
    ) -> None:
        """`camera_side` is the direction, in the tool frame, in which the wrist camera
        sticks out (None: no camera to keep clear); `fingers` keeps grasps' pads clear of
        the table and `palm` the palm clear of the grasped object (None: grasps stay on
        their contacts' midpoint); `contact_points` says where each point a stage may place
        lies in the tool frame [m] (default: the tool centre only)."""
        self.library = library
        self.contact_points = {CONTACT_POINTS[0]: np.zeros(3)}
        self.contact_points.update({k: np.asarray(v, dtype=float)
                                    for k, v in (contact_points or {}).items()})
        self.max_opening_m = max_opening_m
        self.fingers = fingers
        self.palm = palm
        self.camera_side = None if camera_side is None else np.asarray(camera_side, dtype=float)

    def instantiate(
        self,
        step: GroundedStep,
        arm: str,
        current_tcp: Pose,
        rng: np.random.Generator,
        grasp_flip: int | None = None,
        approach_origin: Vector | None = None,
        least_offsets: bool = False,
        opening_m: float | None = None,
    ) -> CartesianPlan:
        """The waypoints of `step` for `arm`, starting from the tool pose `current_tcp`.

        `grasp_flip` picks one of a grasp's two 180-degree twins (0 or 1); None takes the
        one that turns the wrist least from where it is. `approach_origin` is the arm's
        shoulder [m], where side grasps are approached from (default: base_link's origin).
        `least_offsets` takes every offset at the low end of its class's range instead of
        sampling it: the same classes, nearer and lower, what a plan tries when the sampled
        stand-offs, lifts and carries are out of reach; the tolerances are sampled as before.
        `opening_m` is how far the fingers are open where the step starts (closed on what
        they hold): a Release opens `GRASP_OPENING_MARGIN_M` wider, as a grasp opens past
        its contacts, not the whole stroke (None: the whole stroke).

        Raises:
            GroundingInvalid: NaN or out-of-frame points, a normal of bad length.
            CompileError: a zero scale reference, a keypoint the step lacks, a grasp
                that no approach fits.
        """
        _check(step)
        skill = self.library.atomic_skill(step.skill)
        spec = step.artifact["spec"]
        state = _Cursor(current_tcp, grasp_flip=grasp_flip, approach_origin=approach_origin,
                        least_offsets=least_offsets, start=current_tcp, opening=opening_m)
        if step.held is not None:
            # Measured once, at the start: the held object moves with the tool.
            lowest = float(step.held.points[:, 2].min())
            state.held_below = max(0.0, float(current_tcp.position[2]) - lowest)
            if self.fingers is not None:
                # The pads where the fingers stand (closed on what they hold): in a tilted
                # hand an outer pad 10 mm out reaches lower than one at the middle.
                opened = 0.0 if opening_m is None else opening_m
                corners = self.fingers.pad_corners(opened) @ current_tcp.rotation.T
                state.fingers_below = max(0.0, -float(corners[:, 2].min()))
        waypoints: list[Waypoint] = []
        for stage in skill.stages_for(step.mode):
            filled = spec["template"]["stages"][stage.name]
            waypoints.extend(self._stage(step, stage, filled, spec, state, rng))
        return CartesianPlan(step.index, step.skill, arm, tuple(waypoints), state.grasp_flip,
                             frozenset(state.touch_stages), state.grip_width)

    @staticmethod
    def leans_both_ways(step: GroundedStep) -> bool:
        """Whether `step`'s grasp may lean either way (flips `OTHER_LEAN` and after): its
        contract asks for an approach angle range."""
        contract = step.artifact.get("spec", {}).get("contract") or {}
        return bool((contract.get("normal") or {}).get("constraint") == "range")

    @classmethod
    def other_lean(cls, step: GroundedStep, flip: int | None) -> list[int]:
        """The flips still to try once every twin of `flip`'s lean failed: the other
        lean's two where `step`'s grasp may lean either way and `flip` was of the first."""
        first = flip is None or flip < OTHER_LEAN
        return [OTHER_LEAN, OTHER_LEAN + 1] if first and cls.leans_both_ways(step) else []

    # ---- the pieces every primitive uses ---------------------------------------------
    def _offset(
        self, step: GroundedStep, stage: StageDef, filled: dict[str, Any],
        rng: np.random.Generator, state: "_Cursor",
    ) -> float:
        cls = filled["offset"]
        if cls is None or stage.scale is None:
            return 0.0
        geometry = step.held if stage.scale.role == "held" else step.target
        if geometry is None:
            raise CompileError(
                f"step {step.index} ({step.skill}): stage {stage.name} scales by "
                f"{stage.scale}, but the step has no {stage.scale.role} object"
            )
        scale = geometry.dimensions.get(stage.scale.dimension, 0.0)
        span = offset_range(
            self.library.offset_classes[cls], scale, f"{stage.scale} of {geometry.name}"
        )
        sampled = sample_offset(span, rng)  # drawn either way: the tolerances stay the same
        return span.low_m if state.least_offsets else sampled

    @property
    def _keep_m(self) -> float:
        """What the scene check keeps between the hand and the scene [m] (its margin and
        its boxes' growth; 0 without a palm to measure it on)."""
        return 0.0 if self.palm is None else self.palm.keep_m

    def _cleared_withdraw(self, step: GroundedStep, state: "_Cursor", away: Vector,
                          offset: float, point: Vector) -> Pose | None:
        """Where a withdraw from what the hand let go has the fingers off it: their lowest
        corner `FINGER_OVER_M` over where the tool let go (the pads off the contacts), or
        over the object's top where that is lower, straight along `away` (unit) from the
        cursor (in the frame of the stage's `point`); None where that takes the whole
        `offset`, or the withdraw does not rise (a side grasp's). What the fingers pass
        after (a tapering cone narrows above its contacts) is the scene check's."""
        rise = float(away[2])
        if step.held is None or rise < MIN_WITHDRAW_RISE:
            return None
        tool = float(_moved(state.pose, -point).position[2])
        off = min(tool, float(step.held.points[:, 2].max())) + FINGER_OVER_M
        travel = max(0.0, (off - (tool - state.fingers_below)) / rise)
        if travel >= offset:
            return None
        return Pose("tcp", "base_link", state.pose.position + travel * away,
                    state.pose.rotation)

    def _lift_clear_of_table(self, step: GroundedStep, state: "_Cursor", direction: Vector,
                             offset: float) -> float:
        """A lift's offset [m], longer where the object held from the step's start would
        end it less than the scene check's keep and `FINGER_OVER_M` over the table (a flat
        rope lifted by its 12 mm height ended 10 mm over it, and the carry's first turn
        took a corner of its 29 cm box into the margin). A grasp's own lift only breaks
        contact: what it lifts is not held yet where the step starts."""
        rise = float(direction[2])
        if (step.held is None or rise < MIN_WITHDRAW_RISE
                or self.library.atomic_skill(step.skill).contact == "establish"):
            return offset
        lowest = float(state.pose.position[2]) + rise * offset - state.held_below
        need = step.table_height + self._keep_m + FINGER_OVER_M
        return offset + max(0.0, need - lowest) / rise

    def _top_under(self, step: GroundedStep, target: ObjectGeometry, anchor: Pose,
                   state: "_Cursor") -> float:
        """The top [m] a carry over `anchor` comes down onto: the target's, or higher, what
        already stands there (a toy in the box that is taller than its walls): the highest
        point of another object within reach of the anchor in plan, the reach being how far
        the held object or the open fingers extend from the tool, and the palm's keep."""
        keep = self._keep_m
        pad = 0.0 if self.fingers is None else self.fingers.pad.thickness
        spread = self.max_opening_m / 2.0 + pad
        if step.held is not None and state.start is not None:
            offsets = step.held.points[:, :2] - state.start.position[:2]
            spread = max(spread, float(np.linalg.norm(offsets, axis=1).max()))
        top = target.top
        for other in step.obstacles:
            near = np.linalg.norm(other.points[:, :2] - anchor.position[:2], axis=1)
            under = other.points[near <= spread + keep]
            if len(under):
                top = max(top, float(under[:, 2].max()))
        return top

    def _settle_height(self, step: GroundedStep, state: "_Cursor", anchor: Vector,
                       over: Vector, rotation: Vector, offset: float) -> float:
        """The lowest tool height [m] over `over` (x, y) at `rotation` of a settle into a
        container: where the target's points within `HOLLOW_R_M` of the `anchor` in plan
        all lie `HOLLOW_M` or more below its top (a hollow; a cone's tip is its top: inf).
        Each point of the held object clears what lies under it in plan (within `UNDER_M`)
        of the target: its floor (up to `FLOOR_STEP_M` over the floor's lowest point under
        the object) by `offset`, its walls by the scene check's keep; the held object's
        lowest point clears the table by `offset`, and the top of any object already there
        within `BESIDE_M` of it in plan by `offset` and the keep (the check meets their
        boxes, not their points: a penguin let down beside a brick came 2.8 mm from it).
        Above the rim, as before, the held object only ever came down to the rim, and let
        go there it fell the container's depth: a towel hanging 94 mm from its pinch, let
        go with its lowest edge 14 cm over the table, had a withdraw out of reach."""
        target = step.target
        if step.held is None or state.start is None or target is None:
            return np.inf
        at_anchor = np.linalg.norm(target.points[:, :2] - anchor[:2], axis=1) <= HOLLOW_R_M
        if not at_anchor.any() or float(target.points[at_anchor, 2].max()) > \
                target.top - HOLLOW_M:
            return np.inf
        start = state.start
        offsets = ((step.held.points - start.position) @ start.rotation) @ rotation.T
        plan = cKDTree(offsets[:, :2] + over)
        below = -float(offsets[:, 2].min())
        need = step.table_height + below + offset
        keep = self._keep_m
        for other in step.obstacles:
            if len(other.points) and plan.query(other.points[:, :2],
                                                distance_upper_bound=BESIDE_M)[0].min() < BESIDE_M:
                need = max(need, other.top + max(offset, keep) + below)
        near = plan.sparse_distance_matrix(cKDTree(target.points[:, :2]), UNDER_M,
                                           output_type="ndarray")
        if not len(near):
            return need
        held, under = near["i"], near["j"]
        heights = target.points[under, 2]
        clear = np.where(heights <= heights.min() + FLOOR_STEP_M, offset, keep)
        return max(need, float((heights + clear - offsets[held, 2]).max()))

    def _contact_point(self, step: GroundedStep, stage: StageDef) -> Vector:
        """Where the point `stage` places lies in the tool frame [m]."""
        point = self.contact_points.get(stage.point)
        if point is None:
            raise CompileError(
                f"step {step.index} ({step.skill}): stage {stage.name} places the "
                f"{stage.point}, which this robot does not name; it names "
                f"{', '.join(self.contact_points)}")
        return point

    def _keypoint(self, step: GroundedStep, label: str) -> Any:
        keypoint = step.keypoint(label)
        if keypoint is None:
            known = ", ".join(k.label for k in step.keypoints) or "none"
            raise CompileError(
                f"step {step.index} ({step.skill}) has no grounded keypoint {label!r}; "
                f"grounded: {known}"
            )
        return keypoint

    def _anchor(
        self, step: GroundedStep, value: SymbolArg, spec: dict[str, Any], state: _Cursor
    ) -> Pose:
        if value.name == "current":
            return state.pose
        if value.name == "grasp_frame":
            contacts = [self._keypoint(step, k) for k in value.keypoints]
            left, right = _across_wall(*contacts)
            normal = spec["contract"]["normal"]
            if normal["constraint"] in ("upright", "none") and step.held is not None:
                left, right = _square_to_lying(step.held.points, left, right)
            other_lean = state.grasp_flip is not None and state.grasp_flip >= OTHER_LEAN
            grasp = grasp_pose(
                left,
                right,
                normal["constraint"],
                normal.get("range_deg"),
                normal.get("reference"),
                state.approach_origin,
                -1.0 if other_lean else 1.0,
            )
            state.grasp_opening = min(
                grasp.contact_distance_m + GRASP_OPENING_MARGIN_M, self.max_opening_m
            )
            if state.grasp_flip is None:
                state.grasp_flip = self._preferred_twin(grasp.poses, state.pose)
            pose = grasp.poses[state.grasp_flip % 2]
            if self.fingers is None:
                return pose
            held = self._geometry(step, "held")
            heights = (float(held.points[:, 2].min()), float(held.points[:, 2].max()))
            gathers = pinches_along_surface(pose, (contacts[0].normal, contacts[1].normal))
            contents = self.fingers.contents_floor(
                pose, state.grasp_opening, [o.points for o in step.obstacles], self._keep_m)
            height = self.fingers.raised(pose, state.grasp_opening, step.table_height,
                                         heights, step.index, step.skill, gathers, contents)
            state.touches_table = height.touches_table
            final = height.pose
            if self.palm is not None:
                final = self.palm.backed_off(final, held, state.grasp_opening, step.index,
                                             step.skill)
            state.grip_width = (gathered_width(held.points, final.position,
                                               state.grasp_opening / 2.0) if gathers else
                                self.fingers.grip_width(final, state.grasp_opening, held.points))
            return final
        if value.name == "keypoint":
            keypoint = self._keypoint(step, value.keypoints[0])
            inward = -keypoint.normal if keypoint.normal is not None else np.array([0, 0, -1.0])
            return Pose(
                "tcp", "base_link", keypoint.position, _rotation_toward(state.pose.rotation, inward)
            )
        assert value.name == "target_top", value
        target = self._geometry(step, "target")
        top = np.array([*target.centroid[:2], target.top])
        return Pose("tcp", "base_link", top, state.pose.rotation)

    def _preferred_twin(self, poses: tuple[Pose, Pose], current: Pose) -> int:
        """Which twin a grasp takes first: a level grasp the one with the wrist camera
        above the tool (below, it would meet the table); any other the one that turns the
        wrist least from where it is."""
        level = abs(float(poses[0].rotation[2, 0])) < LEVEL_APPROACH
        if level and self.camera_side is not None:
            heights = [float((p.rotation @ self.camera_side)[2]) for p in poses]
            if abs(heights[0] - heights[1]) > 1e-6:
                return int(np.argmax(heights))
        return int(np.argmin([p.distance_to(current)[1] for p in poses]))

    def _geometry(self, step: GroundedStep, role: str) -> ObjectGeometry:
        geometry = step.held if role == "held" else step.target
        if geometry is None:
            raise CompileError(f"step {step.index} ({step.skill}) has no {role} object")
        return geometry

    def _direction(self, step: GroundedStep, value: SymbolArg, state: _Cursor) -> Vector:
        if value.name == "world_up":
            return np.array([0.0, 0.0, 1.0])
        if value.name == "world_down":
            return np.array([0.0, 0.0, -1.0])
        if value.name == "toward_target":
            delta = self._geometry(step, "target").centroid - state.pose.position
            delta[2] = 0.0
            return delta / max(float(np.linalg.norm(delta)), 1e-9)
        assert value.name == "approach", value
        frame = state.anchor or state.pose
        return np.asarray(frame.rotation[:, 0], dtype=float)

    def _tilt(
        self, step: GroundedStep, value: SymbolArg, state: _Cursor, pivot: Vector
    ) -> tuple[Vector, Vector]:
        """A rotation's axis and the pivot it turns about: the one given, except where a
        tilt over the target turns about another (`_tilt_over_target`); the step's later
        rotations over the target (the untilt) turn about the same line."""
        if value.name == "across_target" and step.held is not None and self._over_target(step):
            # A later rotation of the step (untilting) turns back about the same line.
            if state.tilt is None:
                axis, lip = self._tilt_over_target(step, state, step.held.centroid, pivot)
                state.tilt = (axis, pivot if lip is None else lip)
            return state.tilt
        return self._axis(step, value, state, pivot), pivot

    def _axis(
        self, step: GroundedStep, value: SymbolArg, state: _Cursor, pivot: Vector | None = None
    ) -> Vector:
        if value.name == "tool_approach":
            return np.asarray(state.pose.rotation[:, 0], dtype=float)
        if value.name == "tool_closing":
            return np.asarray(state.pose.rotation[:, 1], dtype=float)
        if value.name == "world_z":
            return np.array([0.0, 0.0, 1.0])
        if value.name == "across_target":
            # Not over the target (`_tilt` handles that): a positive angle about
            # cross(z, toward) tips the top toward the target.
            held = step.held.centroid if step.held is not None else state.pose.position
            toward = self._geometry(step, "target").centroid - held
            toward[2] = 0.0
            return np.cross([0.0, 0.0, 1.0], toward / float(np.linalg.norm(toward)))
        assert value.name == "surface_normal", value
        normal = self._keypoint(step, value.keypoints[0]).normal
        if normal is None:
            raise CompileError(
                f"step {step.index} ({step.skill}): keypoint {value.keypoints[0]} has no "
                "grounded normal to turn about"
            )
        return np.asarray(normal, dtype=float)

    def _carried(self, state: _Cursor) -> Vector:
        """The tool's rotation for carrying what it holds over a target: as it is, or, for
        a leaning grasp, turned about the vertical until its lean points straight to the
        arm's own side. A leaning grasp tilts toward its lean over the target
        (`_tilt_over_target`), and the R1-Lite's wrist tips a held object that far only
        outward, to the arm's own side; 30 degrees of yaw either way from there cost the
        tilt up to 20 of its 110 degrees (docs/compiler.md, "Pouring: what the wrist
        reaches")."""
        rotation = np.asarray(state.pose.rotation, dtype=float)
        if not _leaning(rotation) or state.approach_origin is None:
            return rotation
        lean = np.arctan2(float(rotation[1, 0]), float(rotation[0, 0]))
        side = np.copysign(np.pi / 2.0 + np.radians(LEAN_BACK_DEG),
                           float(state.approach_origin[1]))
        turned: Vector = Rotation.from_euler("z", side - lean).as_matrix() @ rotation
        return turned

    def _over_target(self, step: GroundedStep) -> bool:
        """Whether the held object's centre is over the target: within `OVER_TARGET_M` of
        the target's centre, or that far inside its outline (the box of its points)."""
        assert step.held is not None
        target = self._geometry(step, "target")
        centre = step.held.centroid[:2]
        if float(np.linalg.norm(target.centroid[:2] - centre)) < OVER_TARGET_M:
            return True
        low = target.points[:, :2].min(axis=0) + OVER_TARGET_M
        high = target.points[:, :2].max(axis=0) - OVER_TARGET_M
        return bool(np.all(centre > low) and np.all(centre < high))

    def _tilt_over_target(
        self, step: GroundedStep, state: _Cursor, held: Vector, pivot: Vector | None
    ) -> tuple[Vector, Vector | None]:
        """The tilt axis once the held object is over the target, where any direction pours
        into it, and the pivot to turn about (None: the one given):

        - a level approach (a side grasp): a turn of the wrist, about the level axis nearest
          the tool's approach, signed to tip the top toward the pivot's side (away from the
          robot if the pivot is on the axis);
        - a leaning approach (a rim pinch leaning toward its lip): about the closing axis
          through the tool centre, the wrist's pitch that keeps the pinch, signed to tip the
          top toward the lean (turning about the lip instead lifts the tool 45 mm, out of
          reach; the body's dip below the pinch is what the settle's room is for);
        - a vertical approach (a top-down grasp): about the level axis across the line to
          the pivot.

        Raises:
            CompileError: the approach is vertical and the pivot is over the centre.
        """
        up = np.array([0.0, 0.0, 1.0])
        lip = np.zeros(3) if pivot is None else pivot - held
        lip[2] = 0.0
        approach = np.asarray(state.pose.rotation[:, 0], dtype=float)
        level_part = np.array([*approach[:2], 0.0])
        if abs(float(approach[2])) < LEVEL_APPROACH:
            axis: Vector = level_part / float(np.linalg.norm(level_part))
            tips = np.cross(axis, up)  # where a positive angle tips the top
            side = float(np.dot(tips, lip))
            if side < 0.0 or (abs(side) < 1e-9 and float(np.dot(tips, held)) < 0.0):
                axis = -axis
            return axis, None
        if _leaning(np.asarray(state.pose.rotation, dtype=float)):
            lean = level_part / float(np.linalg.norm(level_part))
            closing = np.array([*state.pose.rotation[:2, 1], 0.0])
            axis = closing / float(np.linalg.norm(closing))
            if float(np.dot(np.cross(axis, up), lean)) < 0.0:
                axis = -axis
            return axis, np.asarray(state.pose.position, dtype=float)
        if float(np.linalg.norm(lip)) < 1e-6:
            raise CompileError(
                f"step {step.index} ({step.skill}): no direction to tilt toward: the held "
                "object is over the target and its pivot over its centre"
            )
        return np.cross(up, lip / float(np.linalg.norm(lip))), None

    def _over_dip(self, step: GroundedStep, state: _Cursor, poses: list[Pose]) -> list[Pose]:
        """A rotation's poses raised where the held object would reach lower than where the
        step found it: a cup turned about its rim swings its body below the rim (the pour's
        came 4.8 mm from the box's wall, under the 5 mm margin), and the carry before chose
        the height that clears the target."""
        if step.held is None or state.start is None:
            return poses
        start = state.start
        lowest = float(step.held.points[:, 2].min())
        local = (step.held.points - start.position) @ start.rotation  # in the tool frame
        raised = []
        for pose in poses:
            low = float((local @ pose.rotation.T)[:, 2].min()) + float(pose.position[2])
            state.rise = max(0.0, lowest - low)
            raised.append(Pose(pose.frame, pose.reference,
                               pose.position + np.array([0.0, 0.0, state.rise]), pose.rotation))
        return raised

    def _pivot(self, step: GroundedStep, value: SymbolArg, state: _Cursor) -> Vector:
        if value.name == "tool_center":
            return np.asarray(_moved(state.pose, -state.point).position, dtype=float)
        return np.asarray(self._keypoint(step, value.keypoints[0]).position, dtype=float)

    def _press_depth(self, step: GroundedStep, stage: StageDef, base: Vector,
                     direction: Vector, depth: float, state: _Cursor) -> float:
        """The press's depth [m] along `direction` from `base`, shortened where it would take
        the pressing point below `PRESS_FLOOR_M` over the table. A press that ends within
        the scene check's clearance of the table (a thin object: a cloth pressed onto the
        table through it) is a touch stage, as a fingertip grasp is: the scene check lets
        the fingers that near the table, and the backend's force limit stops what presses
        on."""
        if direction[2] >= 0.0:
            return depth
        end = float(base[2] + depth * direction[2]) - step.table_height
        if end >= FINGERTIP_CLEARANCE_M:
            return depth
        state.touch_stages.add(stage.name)
        if end >= PRESS_FLOOR_M:
            return depth
        return max(0.0, float((PRESS_FLOOR_M + step.table_height - base[2]) / direction[2]))

    # ---- one stage ------------------------------------------------------------------
    def _stage(
        self,
        step: GroundedStep,
        stage: StageDef,
        filled: dict[str, Any],
        spec: dict[str, Any],
        state: _Cursor,
        rng: np.random.Generator,
    ) -> list[Waypoint]:
        offset = self._offset(step, stage, filled, rng, state)
        position_tol, orientation_tol = sample_tolerance(
            self.library.tolerance_classes[filled["tolerance"]], rng
        )
        args: dict[str, Any] = dict(stage.args)
        for name, value in filled.get("params", {}).items():
            args[name] = (
                QuantityArg(float(value["value"]), value["unit"])
                if isinstance(value, dict)
                else SymbolArg(*_parse_symbol(str(value)))
            )
        first = state.last_primitive is None
        # A stage that places another point of the hand than the tool centre works in that
        # point's frame: the cursor moves there now, the poses go back to the tool centre.
        point = state.point = self._contact_point(step, stage)
        state.pose = _moved(state.pose, point)
        poses: list[Pose]
        least: Pose | None = None
        motion = "linear"
        primitive = stage.primitive
        if primitive in ("approach_along", "move_to_anchor"):
            anchor = self._anchor(step, args["anchor"], spec, state)
            state.anchor = anchor
            if primitive == "approach_along":
                back = self._direction(step, args["direction"], state)
                poses = [Pose("tcp", "base_link", anchor.position - offset * back, anchor.rotation)]
                motion = "free" if first else "linear"
            else:
                poses = [anchor]
        elif primitive in ("lift", "retract"):
            direction = self._direction(step, args["direction"], state)
            sign = 1.0 if primitive == "lift" else -1.0
            if primitive == "lift":
                offset = self._lift_clear_of_table(step, state, direction, offset)
            poses = [
                Pose(
                    "tcp",
                    "base_link",
                    state.pose.position + sign * offset * direction,
                    state.pose.rotation,
                )
            ]
            if primitive == "retract" and state.released:
                least = self._cleared_withdraw(step, state, -direction, offset, point)
        elif primitive == "move_above_target":
            anchor = self._anchor(step, args["anchor"], spec, state)
            target = self._geometry(step, "target")
            top = target.top
            if _folds_itself(step):
                # A fold: the target is the cloth in hand. Its top is the flap the hand has
                # lifted and its hang is that flap, so neither says where the hand goes: the
                # offset is over the anchor, on the cloth where the edge lands.
                top = float(anchor.position[2])
                height = top + offset
            else:
                height = max(float(anchor.position[2]), top) + state.held_below + offset
            keep = self._keep_m
            if not _folds_itself(step):
                # What already stands there, taller than the target (a toy in the box):
                # the held object passes over it by the scene check's clearance too.
                standing = self._top_under(step, target, anchor, state)
                if standing > top:
                    top = standing
                    height = max(height, top + state.held_below + keep + FINGER_OVER_M)
            # The fingers stay the scene check's clearance over the target's top too: they
            # reach nearly as low as what they hold (a pen held by the fingertips).
            height = max(height, top + state.fingers_below + keep + FINGER_OVER_M)
            linear = state.last_primitive == "move_above_target"
            rotation = state.pose.rotation if linear else self._carried(state)
            above = np.array([anchor.position[0], anchor.position[1], height])
            if _leaning(rotation) and step.held is not None and state.start is not None:
                # A rim pinch holds the object 4.5 cm aside (a cup): its centre, not the
                # tool, goes over the anchor, or the cup's wall meets the box's when it tilts.
                start = state.start
                centre = rotation @ (start.rotation.T @ (step.held.centroid - start.position))
                above[:2] -= centre[:2]
            if linear and _lets_go_after(step):
                # A settle before letting go: the held object down into the container, over
                # its floor, the fingers still over its top (`_settle_height`).
                lowest = self._settle_height(step, state, anchor.position, above[:2],
                                             rotation, offset)
                fingers = (top + state.fingers_below + keep + FINGER_OVER_M
                           + SETTLE_FINGER_EXTRA_M)
                above[2] = min(height, max(lowest, fingers))
            poses = [Pose("tcp", "base_link", above, rotation)]
            motion = "linear" if linear else "free"
        elif primitive == "lower_to_table":
            # Straight down from where it is: after a straight lift, back where it was taken.
            height = step.table_height + state.held_below + offset
            lowered = np.array([*state.pose.position[:2], height])
            poses = [Pose("tcp", "base_link", lowered, state.pose.rotation)]
        elif primitive == "rotate_about":
            pivot = self._pivot(step, args["pivot"], state)
            axis, pivot = self._tilt(step, args["axis"], state, pivot)
            angle = float(args["angle"].value)
            unraised = Pose(state.pose.frame, state.pose.reference,
                            state.pose.position - np.array([0.0, 0.0, state.rise]),
                            state.pose.rotation)
            poses = _arc(unraised, axis, pivot, angle)
            if args["axis"].name == "across_target":  # a tilt; a turn about the part's axis
                poses = self._over_dip(step, state, poses)  # keeps its height
        elif primitive == "press_along":
            direction = self._direction(step, args["direction"], state)
            base = state.anchor.position if state.anchor is not None else state.pose.position
            depth = self._press_depth(step, stage, base, direction, float(args["depth"].value),
                                      state)
            poses = [Pose("tcp", "base_link", base + depth * direction, state.pose.rotation)]
        else:
            assert primitive == "hold", primitive
            poses = [state.pose]
        poses = [_moved(p, -point) for p in poses]
        least = None if least is None else _moved(least, -point)
        # A fingertip grasp: from the stage that reaches it to the first that lifts away, the
        # fingers are that near the table (the stand-offs before are above it by their
        # offsets, and after the lift they are clear).
        if state.touches_table and (state.touch_stages or primitive == "move_to_anchor"):
            state.touch_stages.add(stage.name)
            if primitive == "lift":
                state.touches_table = False
        opening: float | None = None
        if stage.gripper == "open":
            # Letting go (a Release); a grasp opens before it closes.
            state.released = (step.held is not None and
                              self.library.atomic_skill(step.skill).contact == "terminate")
            opening = state.grasp_opening or self.max_opening_m
            if state.released and state.opening is not None:
                # As wide as a grasp opens past its contacts: the whole stroke swung a
                # tilted hand's outer finger into the wall of the box it let go in.
                opening = min(state.opening + GRASP_OPENING_MARGIN_M, self.max_opening_m)
        elif stage.gripper == "close":
            opening = 0.0
        waypoints = [
            Waypoint(stage.name, pose, position_tol, orientation_tol, motion) for pose in poses[:-1]
        ]
        waypoints.append(
            Waypoint(
                stage.name,
                poses[-1],
                position_tol,
                orientation_tol,
                motion,
                gripper=stage.gripper,
                gripper_opening_m=opening,
                dwell_s=(GRIPPER_DWELL_S if stage.gripper != "keep"
                         else HOLD_DWELL_S if primitive == "hold" else 0.0),
                least_pose=least,
            )
        )
        # Over the target, a leaning hold's yaw is what `_carried` chose for the tilt: kept.
        kept = primitive == "move_above_target" and _leaning(np.asarray(poses[-1].rotation))
        if primitive in CARRY_PRIMITIVES and not kept:
            waypoints = [replace(w, yaw_tolerance_deg=CARRY_YAW_DEG) for w in waypoints]
        state.pose = poses[-1]
        state.last_primitive = primitive
        return waypoints


def _folds_itself(step: GroundedStep) -> bool:
    """Whether the step carries part of what it holds over the same object (a fold)."""
    return (step.held is not None and step.target is not None
            and step.held.name == step.target.name)


def _lets_go_after(step: GroundedStep) -> bool:
    """Whether a Release follows `step` in its meta-skill (a Place's carry, not a Pour's)."""
    context = step.artifact.get("metadata", {}).get("context") or {}
    return any(str(d).startswith("Release") for d in context.get("downstream") or ())


def _across_wall(left: GroundedKeypoint, right: GroundedKeypoint) -> tuple[Vector, Vector]:
    """The two contacts a grasp closes between: as grounded, or, for a pinch of a thin
    upright wall (contacts `THIN_WALL_M` or less apart on faces turned away from each
    other, their normals level), the same span about their midpoint along their normals.
    Across a 4 mm wall a millimetre aside turns the contacts' own line 14 deg: a cup's pads
    then met its wall obliquely and slid off it (the pour of seed 16 closed on nothing).
    A sloping wall (a bowl's) keeps its contacts' line, which its grasps were made for:
    along the normals, 5 of 8 bowls that were picked no longer were."""
    a, b = np.asarray(left.position, dtype=float), np.asarray(right.position, dtype=float)
    span = float(np.linalg.norm(b - a))
    if left.normal is None or right.normal is None or span > THIN_WALL_M or span < 1e-6:
        return a, b
    if max(abs(float(left.normal[2])), abs(float(right.normal[2]))) > LEVEL_CLOSING:
        return a, b
    inward = np.asarray(right.normal, dtype=float) - np.asarray(left.normal, dtype=float)
    if float(np.dot(left.normal, right.normal)) > -0.5 or float(np.dot(inward, b - a)) <= 0.0:
        return a, b
    closing = inward / float(np.linalg.norm(inward))
    middle = (a + b) / 2.0
    return middle - span / 2.0 * closing, middle + span / 2.0 * closing


def _square_to_lying(points: Vector, left: Vector, right: Vector) -> tuple[Vector, Vector]:
    """The contacts of a grasp from above turned about their midpoint in plan until their
    line is square to the held object's own axis there, where the object lies long under
    the pads (its points within `LYING_RADIUS_M` of the midpoint in plan at least
    `LYING_RATIO` times as spread along one axis as across it: a cable, a pen); else as
    they are. The resolver's contacts come from the surface's normals, which on a thin
    cylinder point a little along it: on the suite's USB cable the line between them was
    16 deg off square, the cable under the 20 mm pads spanned 11.6 mm across them for its
    7 mm, and the closing pads pushed it out (4 of 6 trials closed on nothing)."""
    middle = (left + right) / 2.0
    near = points[np.linalg.norm(points[:, :2] - middle[:2], axis=1) <= LYING_RADIUS_M, :2]
    if len(near) < LYING_MIN_POINTS:
        return left, right
    spread = near - near.mean(axis=0)
    values, vectors = np.linalg.eigh(spread.T @ spread / len(spread))
    if values[1] < LYING_RATIO * max(float(values[0]), 1e-12):
        return left, right
    along = vectors[:, 1]
    across = np.array([-along[1], along[0]])
    line = right[:2] - left[:2]
    if float(across @ line) < 0.0:
        across = -across
    half = float(np.linalg.norm(line)) / 2.0
    turned_left, turned_right = left.copy(), right.copy()
    turned_left[:2] = middle[:2] - half * across
    turned_right[:2] = middle[:2] + half * across
    return turned_left, turned_right


def _leaning(rotation: Vector) -> bool:
    """Whether a tool rotation leans (a rim pinch leaning toward its lip): its approach
    `LEANING_APPROACH` or more off vertical and not level, its closing axis level. A pinch
    across a sloping wall (a bowl's) tilts its closing axis instead, and is not one."""
    approach, closing = rotation[:, 0], rotation[:, 1]
    return bool(abs(float(approach[2])) >= LEVEL_APPROACH
                and float(np.linalg.norm(approach[:2])) >= LEANING_APPROACH
                and abs(float(closing[2])) < LEVEL_CLOSING)


def _moved(pose: Pose, offset: Vector) -> Pose:
    """The pose of the point `offset` [m] (in `pose`'s own axes) from `pose`."""
    if not offset.any():
        return pose
    return Pose(pose.frame, pose.reference, pose.position + pose.rotation @ offset,
                pose.rotation)


def _parse_symbol(text: str) -> tuple[str, tuple[str, ...]]:
    name, _, rest = text.partition("(")
    labels = tuple(a.strip() for a in rest.rstrip(")").split(",") if a.strip())
    return name.strip(), labels


def _arc(start: Pose, axis: Vector, pivot: Vector, angle_deg: float) -> list[Pose]:
    """Poses every at most ROTATION_STEP_DEG along a rotation about `axis` through `pivot`."""
    axis = axis / np.linalg.norm(axis)
    steps = max(1, int(np.ceil(abs(angle_deg) / ROTATION_STEP_DEG)))
    poses = []
    for i in range(1, steps + 1):
        turn = Rotation.from_rotvec(axis * np.radians(angle_deg * i / steps)).as_matrix()
        position = pivot + turn @ (start.position - pivot)
        poses.append(Pose("tcp", "base_link", position, turn @ start.rotation))
    return poses
