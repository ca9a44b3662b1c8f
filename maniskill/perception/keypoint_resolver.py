"""Contract keypoints resolved on an object's coloured cloud: each description read as a
query (`keypoint_description`), its part found from geometry and colour (`object_parts`),
its relations applied to the part's points, and a grasp pair checked against the opening.

A query is answered in order: the part chain narrows the cloud (a region such as the head
or the handle, then a surface such as its side or top), heights filter it, relations keep
the slab of points nearest their extreme (nearest the robot, farthest to the left, ...),
and a reference places the point across from, under, or beside an earlier keypoint. The
point is a real cloud point, with its normal, except for a centre or an opening, whose
centre lies on no surface. Every step is recorded as evidence. A colour or a region the
object lacks ("the handle" of a bowl) leaves the keypoint unresolved; a surface not found is
dropped with a warning (a fallback, counted), never silently.

The candidates left are ranked (nearest their mean first; a centre before the face's points
nearest it) and the first whose normal passes the step's normal constraint is taken
(`normal_constraint.py` says which vector is checked against what, per label); if none
passes the keypoint is unresolved, with the best angle seen. A cloud without normals (all
zero: a camera cloud built without them) gets estimated ones (`normal_estimation.py`)
where the resolver is asked to.
"""

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.geometry.footprint_rectangle import ROUND
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_description import (
    KeypointQuery,
    load_keypoint_words,
    parse_description,
)
from maniskill.perception.normal_constraint import CLOSING, NO_CONSTRAINT, NormalConstraint
from maniskill.perception.object_parts import (
    PARTS,
    colour_mask,
    footprint_extents,
    heights,
    is_elongated,
    principal_axis,
)

Vector = NDArray[np.float64]

#: Parts that are regions of the object (applied first), then surfaces within them.
REGIONS = ("head", "handle", "cap", "neck", "body")
#: Points within this distance [m] of a relation's extreme form its slab.
SLAB_M = 0.005
#: A height filter keeps points within this fraction of the object's height (at least 3 mm).
HEIGHT_BAND = 0.06
#: "One side": the points whose normal is within this (of its z, a sine) of the most level.
LEVEL_BAND = 0.15
#: Points within this [m] of the row nearest a wanted height are on that row.
ROW_M = 0.002
#: "The left side": the points whose normal faces left within this much (cosine) of the
#: one facing it most.
FACING_BAND = 0.1
#: Two grasp contacts closer than this [m] are one point: no pinch.
MIN_SPAN_M = 0.002
#: A pinch's second contact (under the first, or across a wall) lies within this of it [m].
PINCH_REACH_M = 0.02
#: A grasp may span at most the gripper's opening less this margin [m] (two sides of the
#: grounding error plus tracking).
OPENING_MARGIN_M = 0.010


class KeypointUnresolved(Exception):
    """A keypoint no point of the cloud answers (`label`, `why`); the grounder turns it into
    GroundingFailed with the step."""

    def __init__(self, label: str, why: str) -> None:
        self.label, self.why = label, why
        super().__init__(f"keypoint {label}: {why}")


@dataclass(frozen=True)
class KeypointEvidence:
    """How a keypoint was found: the description's terms used, what narrowed the points
    (step, points left), warnings (a part dropped: a fallback), the chosen point's normal
    angle [deg] under the step's normal constraint (None: not checked) and how many
    better-ranked candidates were `rejected` because their normal failed it."""

    label: str
    terms: tuple[str, ...]
    steps: tuple[tuple[str, int], ...]
    warnings: tuple[str, ...] = ()
    normal_angle_deg: float | None = None
    rejected: int = 0

    @property
    def fell_back(self) -> bool:
        """Some part of the description could not be found and was dropped."""
        return bool(self.warnings)


@dataclass
class _Points:
    """The indices still in play and how they got there."""

    cloud: ColouredCloud
    index: NDArray[np.int64]
    steps: list[tuple[str, int]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def keep(self, why: str, mask: NDArray[np.bool_], optional: bool = False) -> None:
        kept = self.index[mask]
        if len(kept) == 0:
            if optional:
                self.warnings.append(f"{why}: no point of it; dropped")
                return
            raise ValueError(why)
        self.index = kept
        self.steps.append((why, len(kept)))

    @property
    def points(self) -> Vector:
        return np.asarray(self.cloud.points[self.index])

    @property
    def normals(self) -> Vector:
        return np.asarray(self.cloud.normals[self.index])

    def sub(self) -> ColouredCloud:
        return ColouredCloud(self.cloud.name, self.points, self.normals,
                             self.cloud.colours[self.index])


@dataclass(frozen=True)
class ResolvedKeypoint:
    """A keypoint with its evidence."""

    keypoint: GroundedKeypoint
    evidence: KeypointEvidence


def _slab(score: Vector, lowest: bool) -> NDArray[np.bool_]:
    extreme = score.min() if lowest else score.max()
    return np.asarray(np.abs(score - extreme) <= SLAB_M)


def _axis_centre(cloud: ColouredCloud) -> Vector:
    return np.asarray(np.median(cloud.points[:, :2], axis=0))


class KeypointResolver:
    """Resolves one step's contract keypoints (see the module docstring). With
    `estimate_normals`, a cloud whose normals are all zero gets estimated ones first."""

    def __init__(self, max_opening_m: float = 0.1, estimate_normals: bool = False) -> None:
        self.max_opening_m = max_opening_m
        self.estimate_normals = estimate_normals
        self.words = load_keypoint_words()
        self.palette = dict(self.words.colours)

    def resolve(self, keypoints: Mapping[str, Mapping[str, str]],
                clouds: Mapping[str, ColouredCloud], names: Mapping[str, Sequence[str]],
                target: str | None = None, normal_constraint: NormalConstraint | None = None
                ) -> list[ResolvedKeypoint]:
        """Every keypoint of `keypoints` (label → {role, description}) on the cloud of its
        role (`clouds` by role); `names[role]` are the names to take out of descriptions;
        each point's normal must pass `normal_constraint` (the contract's,
        `NormalConstraint.from_contract`; None: unchecked) where it applies to the label.

        Raises:
            KeypointUnresolved: a keypoint no point answers, none whose normal passes the
                constraint, or a grasp wider than the opening allows.
        """
        constraint = NO_CONSTRAINT if normal_constraint is None else normal_constraint
        if self.estimate_normals:
            # open3d only where it is used: it takes most of a second to import.
            from maniskill.perception import normal_estimation

            clouds = {role: normal_estimation.with_normals(c) for role, c in clouds.items()}
        labels = list(keypoints)
        done: dict[str, GroundedKeypoint] = {}
        out: list[ResolvedKeypoint] = []
        for label, entry in keypoints.items():
            role = entry["role"]
            if role not in clouds:
                continue  # the role has no object in this step (a lift's target point)
            query = parse_description(label, entry.get("description", ""), names.get(role, ()),
                                      target, labels)
            fallback = None
            if not query.says_something:
                # Nothing said (A1 withholds descriptions) or nothing understood: the label's
                # default, said in the evidence.
                fallback = (f"description {'not understood' if query.description else 'withheld'}"
                            f": the default for {label}")
                query = parse_description(label, self.words.default(label), (), target, labels)
            others = {r: c for r, c in clouds.items() if r != role}
            resolved = self._one(query, clouds[role], others, done, constraint, fallback)
            done[label] = resolved.keypoint
            out.append(resolved)
        pinch = self._wall_pinch(keypoints, clouds, names, target, labels, done, constraint)
        if pinch is not None:
            done[CLOSING] = pinch.keypoint
            out = [pinch if r.keypoint.label == CLOSING else r for r in out]
        self._check_opening(done)
        return out

    def _wall_pinch(self, keypoints: Mapping[str, Mapping[str, str]],
                    clouds: Mapping[str, ColouredCloud], names: Mapping[str, Sequence[str]],
                    target: str | None, labels: Sequence[str],
                    done: Mapping[str, GroundedKeypoint], constraint: NormalConstraint,
                    ) -> ResolvedKeypoint | None:
        """A grasp across a container too wide for the opening (a 92 mm cup, a 90 mm hand
        span) taken by its wall instead: grasp_right on the other face of the rim section
        grasp_left lies on, said as a warning (None: the grasp fits, or there is no wall to
        pinch there and the width stands)."""
        left, right = done.get("grasp_left"), done.get(CLOSING)
        if left is None or right is None or left.normal is None:
            return None
        span = float(np.linalg.norm(left.position - right.position))
        limit = self.max_opening_m - OPENING_MARGIN_M
        role = keypoints[CLOSING]["role"]
        if span <= limit or role not in clouds:
            return None
        cloud = clouds[role]
        outward = float(left.normal[:2] @ (left.position[:2] - _axis_centre(cloud))) > 0.0
        face = "inner" if outward else "outer"
        description = f"the point of the same rim section on the {face} face, opposite grasp_left"
        query = parse_description(CLOSING, description, names.get(role, ()), target, labels)
        others = {r: c for r, c in clouds.items() if r != role}
        why = (f"the grasp across spans {1000 * span:.1f} mm, more than the opening "
               f"{1000 * self.max_opening_m:.0f} mm less {1000 * OPENING_MARGIN_M:.0f} mm: "
               f"its wall pinched at grasp_left instead ({description})")
        try:
            return self._one(query, cloud, others, done, constraint, why)
        except KeypointUnresolved:
            return None

    def _check_opening(self, done: Mapping[str, GroundedKeypoint]) -> None:
        left, right = done.get("grasp_left"), done.get("grasp_right")
        if left is None or right is None:
            return
        span = float(np.linalg.norm(left.position - right.position))
        if span < MIN_SPAN_M:
            raise KeypointUnresolved("grasp_right", f"it lies {1000 * span:.1f} mm from "
                                     "grasp_left: there is nothing between them to grasp")
        limit = self.max_opening_m - OPENING_MARGIN_M
        if span > limit:
            raise KeypointUnresolved("grasp_right", f"the grasp spans {1000 * span:.1f} mm, "
                                     f"more than the opening {1000 * self.max_opening_m:.0f} mm "
                                     f"less {1000 * OPENING_MARGIN_M:.0f} mm")

    def _one(self, query: KeypointQuery, cloud: ColouredCloud,
             others: Mapping[str, ColouredCloud], done: Mapping[str, GroundedKeypoint],
             constraint: NormalConstraint = NO_CONSTRAINT,
             fallback: str | None = None) -> ResolvedKeypoint:
        if len(cloud) == 0:
            raise KeypointUnresolved(query.label, f"the cloud of '{cloud.name}' is empty")
        broken = int((~np.isfinite(cloud.points).all(axis=1)).sum())
        if broken:
            # A sensor's bad pixels: never a silent wrong point.
            raise KeypointUnresolved(query.label, f"{broken} of the {len(cloud)} points of "
                                     f"'{cloud.name}' are NaN or infinite")
        state = _Points(cloud, np.arange(len(cloud)))
        warnings: list[str] = [] if fallback is None else [fallback]
        if query.unknown:
            warnings.append(f"words not understood: {', '.join(query.unknown)}")
        try:
            self._narrow(query, state)
            self._relate(query, state, others, done)
        except ValueError as error:
            raise KeypointUnresolved(query.label, f"no point of '{cloud.name}' is {error}") \
                from None
        positions, normals = self._candidates(query, state)
        vectors, left = normals, done.get("grasp_left")
        if query.label == CLOSING:  # a grasp: its closing line, unchecked without a left
            lines = positions - (positions[0] if left is None else left.position)
            vectors = lines / np.maximum(np.linalg.norm(lines, axis=1), 1e-9)[:, None]
            constraint = NO_CONSTRAINT if left is None else constraint
        chosen, angle = _choose(query.label, vectors, constraint)
        length = float(np.linalg.norm(normals[chosen]))
        normal = normals[chosen] / length if length > 0.5 else None
        evidence = KeypointEvidence(query.label, query.terms, tuple(state.steps),
                                    tuple(warnings + state.warnings), angle, chosen)
        return ResolvedKeypoint(GroundedKeypoint(query.label, positions[chosen].copy(), normal),
                                evidence)

    def _narrow(self, query: KeypointQuery, state: _Points) -> None:
        """The colour, the regions, then the surfaces of the part chain. A colour or a region
        the object lacks ("the handle" of a bowl) leaves the keypoint unresolved; a surface
        not found is dropped with a warning (a fallback)."""
        if query.colour is not None:
            state.keep(f"{query.colour}", colour_mask(state.sub(), query.colour, self.palette))
        ordered = sorted(query.parts, key=lambda p: (p not in REGIONS, query.parts.index(p)))
        surfaces = [p for p in ordered if p not in REGIONS and p not in ("side", "centre")]
        for part in ordered:
            if part == "side" and surfaces:
                continue  # "the rim on the side nearest the robot": a side of it, not a face
            if part in ("centre", "opening", "body"):
                if part == "opening":
                    state.keep("the rim", PARTS["rim"](state.sub()), optional=True)
                continue
            state.keep(f"the {part}", PARTS[part](state.sub()), optional=part not in REGIONS)

    def _relate(self, query: KeypointQuery, state: _Points, others: Mapping[str, ColouredCloud],
                done: Mapping[str, GroundedKeypoint]) -> None:
        relations = query.relations
        whole = state.cloud
        h = heights(whole)[state.index]
        height = whole.points[:, 2].max() - whole.points[:, 2].min()
        band = max(HEIGHT_BAND * height, 0.003)
        wanted = query.height if query.height is not None else (
            0.5 if "mid_height" in relations else None)
        if wanted is not None:
            state.keep(f"at {wanted:.2f} of its height", np.abs(h - wanted * height) <= band)
        if "below_rim" in relations:
            state.keep("below the rim", heights(whole)[state.index] < 0.85 * height,
                       optional=True)
        if "middle_of_length" in relations:
            axis = principal_axis(whole.points)
            along = (state.points - whole.points.mean(axis=0)) @ axis
            length = float(np.ptp(whole.points @ axis))
            state.keep("at the middle of its length", np.abs(along) <= 0.1 * length)
        # Across the part, not the whole object: a head may sit off its body's axis.
        centre = _axis_centre(state.sub())
        if relations & {"inside", "outside"}:
            radial = state.points[:, :2] - centre
            facing = np.einsum("ij,ij->i", state.normals[:, :2], radial)
            inside = "inside" in relations
            state.keep("the inner face" if inside else "the outer face",
                       facing < 0 if inside else facing > 0)
        if "across_long_axis" in relations:
            self._long_side(state, first=query.reference is None)
        reference = None if query.reference is None else done.get(query.reference[1])
        if reference is not None and query.reference is not None:
            self._refer(query.reference[0], reference, state, centre,
                        same_height="same_height" in relations)
            return
        for name, said, lowest in (("nearest_robot", "nearest the robot", True),
                                   ("farthest_robot", "farthest from the robot", False),
                                   ("left", "farthest to the left", False),
                                   ("right", "farthest to the right", True)):
            if name in relations and name in ("left", "right") and "side" in query.parts:
                self._side_facing(state, 1.0 if name == "left" else -1.0)
                continue
            if name in relations:
                # The robot stands at base_link's origin; its left is +y.
                score = (state.points[:, 1] if name in ("left", "right")
                         else np.linalg.norm(state.points[:, :2], axis=1))
                state.keep(said, _slab(score, lowest))
                # The extreme of a wall is its outer face: the slab holds both of a thin
                # wall's faces, and the inner one would pinch the wall, not the object (nor
                # would the end face of a segment of a polygonal wall, facing sideways).
                outward = (np.array([0.0, 1.0 if name == "left" else -1.0, 0.0])
                           if name in ("left", "right") else
                           np.array([*(state.points[:, :2].mean(axis=0)
                                       * (-1.0 if lowest else 1.0)), 0.0]))
                length = max(float(np.linalg.norm(outward)), 1e-9)
                facing = state.normals @ (outward / length) > 0.5
                if facing.any() and not facing.all():  # a preference: a top has no such face
                    state.keep("on its outer face", facing)
        if "nearest_target" in relations and "target" in others:
            toward = _axis_centre(others["target"])
            state.keep("nearest the target", _slab(
                np.linalg.norm(state.points[:, :2] - toward, axis=1), True))
        if relations & {"widest", "narrowest"}:
            z, axis = state.points[:, 2], principal_axis(state.points)[:2]
            slices = np.round((z - z.min()) / 0.005).astype(int)
            widths = {s: float(np.ptp(state.points[slices == s, :2] @ axis))
                      for s in set(slices.tolist())}
            pick = (max if "widest" in relations else min)(widths, key=lambda s: widths[s])
            state.keep("where it is widest" if "widest" in relations else
                       "where it is narrowest", slices == pick)
        if wanted is not None:
            # The band let a relation run to its edge (on a sloping wall, the nearest point
            # of the band is its bottom): back to the row nearest the height asked for.
            off = np.abs(heights(whole)[state.index] - wanted * height)
            state.keep("nearest that height", off <= off.min() + ROW_M)
        elif "side" in query.parts and not any(p not in (*REGIONS, "side", "centre")
                                               for p in query.parts):
            # "A point on one side": where the side is upright (a lying rope's or pen's
            # equator), not where it curves under toward the table or over toward the top.
            level = np.abs(state.normals[:, 2])
            state.keep("where its side is upright", level <= level.min() + LEVEL_BAND)

    def _side_facing(self, state: _Points, sign: float) -> None:
        """"The left side of the handle": the face that looks most that way, not the points
        farthest that way (on a yawed handle, its end). On an elongated part, its side is a
        long face: never an end, even where the part points left."""
        part = state.sub()
        if is_elongated(part):
            axis = principal_axis(part.points)
            state.keep("along its length", np.abs(state.normals @ axis) < 0.5, optional=True)
        facing = sign * state.normals[:, 1]
        state.keep("the side facing left" if sign > 0 else "the side facing right",
                   facing >= facing.max() - FACING_BAND)

    def _long_side(self, state: _Points, first: bool) -> None:
        """A grasp across the long axis: the faces along the length (normals along the
        footprint's short axis); the first contact takes the one on the robot's left, or,
        where the object points to the left, the one facing the robot."""
        axis = principal_axis(state.cloud.points)  # the whole object's length
        short = np.array([-axis[1], axis[0], 0.0])
        along_short = state.normals @ short
        state.keep("along its length", np.abs(along_short) > 0.7)
        if not first:
            return
        sign = 1.0 if short[1] >= 0 else -1.0
        if abs(short[1]) < 0.3:  # the long axis runs left to right: the face toward the robot
            toward = -np.mean(state.points[:, :2], axis=0)
            sign = 1.0 if float(np.dot(short[:2], toward)) >= 0 else -1.0
        state.keep("the long side on the left" if abs(short[1]) >= 0.3 else
                   "the long side facing the robot", sign * (state.normals @ short) > 0.7)
        # The face itself, not a stud's or a rib's side set back from it.
        state.keep("its outermost face", _slab(sign * (state.points @ short), False))

    def _refer(self, kind: str, reference: GroundedKeypoint, state: _Points, centre: Vector,
               same_height: bool) -> None:
        if same_height:
            near = np.abs(state.points[:, 2] - reference.position[2]) <= 0.004
            if near.any():
                state.keep("at the same height", near)
        points = state.points
        if kind in ("under", "same_section"):
            # Under it: the nearest point below in plan; on the same section (a wall's
            # other face): the nearest point in space, across the wall's thickness.
            offset = np.linalg.norm((points - reference.position)[:, :2 if kind == "under"
                                                                   else 3], axis=1)
            below = points[:, 2] < reference.position[2] - MIN_SPAN_M
            # Within a pinch's reach of it: under it in plan, or across a wall.
            others = (offset <= PINCH_REACH_M) & (below if kind == "under"
                                                   else offset > MIN_SPAN_M)
            if not others.any():
                raise ValueError(f"{'under' if kind == 'under' else 'beside'} the reference "
                                 "but the reference itself (one layer)")
            state.keep("under it" if kind == "under" else "on the same section",
                       others & _slab(np.where(others, offset, np.inf), True))
            return
        # Opposite: the antipodal point. Along the reference's inward normal, among points
        # whose normal faces the other way (a beak or a wrench's head beside the line
        # does not count); without a normal, or on a round part, across its centre line (a
        # cone's or a cup's wall is a polygon whose faces' normals miss the axis).
        length, width = footprint_extents(state.points)
        round_part = width >= ROUND * length
        if round_part:
            # The axis at the reference's height: a snout or a handle lower down does not
            # pull it aside.
            level = np.abs(state.points[:, 2] - reference.position[2]) <= PINCH_REACH_M / 4
            if int(level.sum()) >= 3:
                centre = np.asarray(np.median(state.points[level, :2], axis=0))
        direction = centre - reference.position[:2]
        normal = reference.normal
        if normal is not None and float(np.linalg.norm(normal[:2])) > 0.3:
            if not round_part:
                direction = -np.asarray(normal[:2])
            # In plan: high on a sphere the point level with the reference faces up as much
            # as back, and is still the one across from it.
            level = state.normals[:, :2]
            sideways = np.linalg.norm(level, axis=1)
            inward = np.asarray(normal[:2]) / float(np.linalg.norm(normal[:2]))
            facing = np.where(sideways > 0.3, (level @ inward) / np.maximum(sideways, 1e-9),
                              1.0)
            if (facing < -0.5).any():
                state.keep("facing the other way", facing < -0.5)
        if float(np.linalg.norm(direction)) < 1e-6:
            direction = -reference.position[:2]
        direction = direction / float(np.linalg.norm(direction))
        relative = state.points[:, :2] - reference.position[:2]
        along = relative @ direction
        # Off the level line through the reference: sideways, and in height (a pair at two
        # heights would tilt the closing axis).
        lateral = np.hypot(relative @ np.array([-direction[1], direction[0]]),
                           state.points[:, 2] - reference.position[2])
        ahead = along > 0.0
        if not ahead.any():
            raise ValueError("across from the reference")
        state.keep("across from the reference", ahead & (lateral <= lateral[ahead].min() + 0.003))
        beyond = (state.points[:, :2] - reference.position[:2]) @ direction
        state.keep("the farthest across", _slab(beyond, False))

    def _candidates(self, query: KeypointQuery, state: _Points) -> tuple[Vector, Vector]:
        """The points the keypoint may be and their normals (a zero row: none), best first:
        the cloud points nearest their mean; a face's centre (with its mean normal) before
        them; an opening's centre alone (it faces up, on no surface)."""
        points, normals = state.points, state.normals
        mean = points.mean(axis=0)
        if "opening" in query.parts:
            mean[2] = points[:, 2].max()
            return mean[None, :], np.array([[0.0, 0.0, 1.0]])
        order = np.argsort(np.linalg.norm(points - mean, axis=1), kind="stable")
        if "centre" not in query.parts:
            return points[order], normals[order]
        # A face's centre, with the face's mean normal (a side face's, a top's).
        facing = normals.mean(axis=0)
        length = float(np.linalg.norm(facing))
        facing = facing / length if length > 0.5 else np.array([0.0, 0.0, 1.0])
        return np.vstack([mean, points[order]]), np.vstack([facing, normals[order]])


def _choose(label: str, normals: Vector, constraint: NormalConstraint
            ) -> tuple[int, float | None]:
    """The first candidate whose vector (its normal; a closing line) passes `constraint`
    and its angle [deg] (None: the constraint does not apply to `label`, the first one).

    Raises:
        KeypointUnresolved: no candidate's vector passes, with the best angle seen.
    """
    if not constraint.applies_to(label):
        return 0, None
    angles, excess = constraint.measure(label, normals)
    passing = np.flatnonzero(excess <= 0.0)
    if len(passing):
        return int(passing[0]), float(angles[passing[0]])
    seen = "none has one" if np.isnan(excess).all() else \
        f"best {angles[int(np.nanargmin(excess))]:.1f}°"
    raise KeypointUnresolved(label, f"no candidate's {constraint.describe(label)} ({seen})")
