"""Contract keypoints resolved on an object's coloured cloud: each description read as a
query (`keypoint_description`), its part found from geometry and colour (`object_parts`),
its relations applied to the part's points (`keypoint_relations`, `keypoint_reference`),
and a grasp pair checked against the opening.

A query is answered in order: the part chain narrows the cloud (a region such as the head
or the handle, then a surface such as its side or top), heights filter it, relations keep
the slab of points nearest their extreme (nearest the robot, farthest to the left, ...),
and a reference places the point across from, under, or beside an earlier keypoint. The
point is a real cloud point, with its normal, except for a centre or an opening, whose
centre lies on no surface. Every step is recorded as evidence. A colour or a region the
object lacks ("the handle" of a bowl) leaves the keypoint unresolved; a surface not found is
dropped with a warning (a fallback, counted), never silently.

The candidates left are ranked and the first whose normal passes the step's normal
constraint is taken (`keypoint_candidates`); if none passes the keypoint is unresolved. A
cloud without normals (all zero: a camera cloud built without them) gets estimated ones
(`normal_estimation.py`) where the resolver is asked to.
"""

from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.finger_room import FINGER_REACH_M, finger_room, room_among
from maniskill.perception.keypoint_candidates import CENTRES, choose_candidate, ranked_candidates
from maniskill.perception.keypoint_description import (
    KeypointQuery,
    load_keypoint_words,
    parse_description,
)
from maniskill.perception.keypoint_records import (
    KeypointEvidence,
    KeypointUnresolved,
    ResolvedKeypoint,
)
from maniskill.perception.keypoint_reference import MIN_SPAN_M
from maniskill.perception.keypoint_relations import axis_centre, relate
from maniskill.perception.narrowed_points import REGIONS, NarrowedPoints
from maniskill.perception.normal_constraint import CLOSING, NO_CONSTRAINT, NormalConstraint
from maniskill.perception.object_parts import PARTS, colour_mask

Vector = NDArray[np.float64]

#: The keypoints a finger goes to.
GRASP_LABELS = ("grasp_left", CLOSING)
#: A grasp may span at most the gripper's opening less this margin [m] (two sides of the
#: grounding error plus tracking).
OPENING_MARGIN_M = 0.010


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
                target: str | None = None, normal_constraint: NormalConstraint | None = None,
                surroundings: Mapping[str, Vector] | None = None) -> list[ResolvedKeypoint]:
        """Every keypoint of `keypoints` (label → {role, description}) on the cloud of its
        role (`clouds` by role); `names[role]` are the names to take out of descriptions;
        each point's normal must pass `normal_constraint` (the contract's,
        `NormalConstraint.from_contract`; None: unchecked) where it applies to the label.
        `surroundings` are the points of every object in view by name (N x 3) [m]: a grasp
        from above keeps its fingers clear of those that are not its own object.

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
        arounds = {role: _around(surroundings, cloud) for role, cloud in clouds.items()}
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
            resolved = self._one(query, clouds[role], others, done, constraint, fallback,
                                 arounds[role])
            done[label] = resolved.keypoint
            out.append(resolved)
        pinch = self._wall_pinch(keypoints, clouds, names, target, labels, done, constraint,
                                 arounds)
        if pinch is not None:
            done[CLOSING] = pinch.keypoint
            out = [pinch if r.keypoint.label == CLOSING else r for r in out]
        self._check_opening(done)
        return out

    def _wall_pinch(self, keypoints: Mapping[str, Mapping[str, str]],
                    clouds: Mapping[str, ColouredCloud], names: Mapping[str, Sequence[str]],
                    target: str | None, labels: Sequence[str],
                    done: Mapping[str, GroundedKeypoint], constraint: NormalConstraint,
                    arounds: Mapping[str, Vector | None] | None = None,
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
        outward = float(left.normal[:2] @ (left.position[:2] - axis_centre(cloud))) > 0.0
        face = "inner" if outward else "outer"
        description = f"the point of the same rim section on the {face} face, opposite grasp_left"
        query = parse_description(CLOSING, description, names.get(role, ()), target, labels)
        others = {r: c for r, c in clouds.items() if r != role}
        why = (f"the grasp across spans {1000 * span:.1f} mm, more than the opening "
               f"{1000 * self.max_opening_m:.0f} mm less {1000 * OPENING_MARGIN_M:.0f} mm: "
               f"its wall pinched at grasp_left instead ({description})")
        try:
            return self._one(query, cloud, others, done, constraint, why,
                             (arounds or {}).get(role))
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
             fallback: str | None = None, around: Vector | None = None) -> ResolvedKeypoint:
        if len(cloud) == 0:
            raise KeypointUnresolved(query.label, f"the cloud of '{cloud.name}' is empty")
        broken = int((~np.isfinite(cloud.points).all(axis=1)).sum())
        if broken:
            # A sensor's bad pixels: never a silent wrong point.
            raise KeypointUnresolved(query.label, f"{broken} of the {len(cloud)} points of "
                                     f"'{cloud.name}' are NaN or infinite")
        state = NarrowedPoints(cloud, np.arange(len(cloud)))
        warnings: list[str] = [] if fallback is None else [fallback]
        if query.unknown:
            warnings.append(f"words not understood: {', '.join(query.unknown)}")
        try:
            self._narrow(query, state)
            if (query.label in GRASP_LABELS and constraint.constraint == "upright"
                    and (query.reference is None or query.reference[0] != "under")):
                # A top-down grasp: only where a finger coming down beside the contact
                # meets nothing of the object (not under a handle's bar). A pinch's lower
                # contact lies under the upper on purpose.
                state.keep("with room for a finger from above",
                           finger_room(cloud.points, state.points, state.normals),
                           optional=True)
            if (query.label in GRASP_LABELS and constraint.constraint != "horizontal"
                    and around is not None):
                # Fingers from above stay clear of what stands around, on both faces of a
                # pinched rim (a brick leaning inside the cup).
                state.keep("clear of the objects around",
                           room_among(around, state.points, state.normals,
                                      across_wall="rim" in query.parts),
                           optional=True)
            relate(query, state, others, done)
        except ValueError as error:
            raise KeypointUnresolved(query.label, f"no point of '{cloud.name}' is {error}") \
                from None
        positions, normals = ranked_candidates(query, state)
        vectors, left = normals, done.get("grasp_left")
        if query.label == CLOSING:  # a grasp: its closing line, unchecked without a left
            lines = positions - (positions[0] if left is None else left.position)
            vectors = lines / np.maximum(np.linalg.norm(lines, axis=1), 1e-9)[:, None]
            constraint = NO_CONSTRAINT if left is None else constraint
        chosen, angle = choose_candidate(query.label, vectors, constraint)
        length = float(np.linalg.norm(normals[chosen]))
        normal = normals[chosen] / length if length > 0.5 else None
        evidence = KeypointEvidence(query.label, query.terms, tuple(state.steps),
                                    tuple(warnings + state.warnings), angle, chosen)
        return ResolvedKeypoint(GroundedKeypoint(query.label, positions[chosen].copy(), normal),
                                evidence)

    def _narrow(self, query: KeypointQuery, state: NarrowedPoints) -> None:
        """The colour, the regions, then the surfaces of the part chain. A colour or a region
        the object lacks ("the handle" of a bowl) leaves the keypoint unresolved; a surface
        not found is dropped with a warning (a fallback)."""
        if query.colour is not None:
            state.keep(f"{query.colour}", colour_mask(state.sub(), query.colour, self.palette))
        ordered = sorted(query.parts, key=lambda p: (p not in REGIONS, query.parts.index(p)))
        surfaces = [p for p in ordered if p not in REGIONS and p not in ("side", *CENTRES)]
        for part in ordered:
            if part == "side" and surfaces:
                continue  # "the rim on the side nearest the robot": a side of it, not a face
            if part in (*CENTRES, "opening", "body"):
                if part == "opening":
                    state.keep("the rim", PARTS["rim"](state.sub()), optional=True)
                continue
            state.keep(f"the {part}", PARTS[part](state.sub()), optional=part not in REGIONS)


def _around(surroundings: Mapping[str, Vector] | None, cloud: ColouredCloud
            ) -> Vector | None:
    """The points of every object in `surroundings` but `cloud`'s own that could block a
    finger at one of its points (within `FINGER_REACH_M` of its box in plan), stacked (None:
    none given)."""
    if surroundings is None:
        return None
    own = np.asarray(cloud.points, dtype=float)
    low = own[:, :2].min(axis=0) - FINGER_REACH_M if len(own) else np.zeros(2)
    high = own[:, :2].max(axis=0) + FINGER_REACH_M if len(own) else np.zeros(2)
    parts = []
    for name, points in surroundings.items():
        if name == cloud.name:
            continue
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        parts.append(points[np.all((points[:, :2] >= low) & (points[:, :2] <= high), axis=1)])
    return np.concatenate(parts) if parts else np.zeros((0, 3))
