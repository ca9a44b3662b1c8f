"""The `oracle` grounder: exact coloured clouds sampled from the simulated world's true
geometry (`sim/geom_cloud`), then the keypoint resolver every grounder uses
(`perception/keypoint_resolver`): the contract's descriptions answered on the clouds.

It differs from perception in sensing only: it never reads part names or poses, only the
surfaces as they are now. Only the MuJoCo backend can offer it.

A MoveTo over a container before a Release (the held object is put in) whose target point
asks for the container's opening or centre is placed on the container's free floor instead
(`perception/free_floor`): what is already there is read from every object's cloud now, the
held object's footprint from its own, and the tool's offset from the footprint's centre from
the grasp this grounder last placed on it.
"""

from collections.abc import Mapping

import numpy as np

from maniskill.artifacts.hashing import content_hash
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.free_floor import (
    NoFreeFloor,
    choose_spot,
    container_floor,
    footprint_of,
)
from maniskill.perception.grounder import Grounding, GroundingFailed, GroundingRequest
from maniskill.perception.keypoint_description import parse_description
from maniskill.perception.keypoint_records import (
    KeypointEvidence,
    KeypointUnresolved,
    ResolvedKeypoint,
)
from maniskill.perception.keypoint_resolver import KeypointResolver
from maniskill.perception.normal_constraint import NormalConstraint
from maniskill.perception.object_dimensions import object_dimensions
from maniskill.perception.observation import Observation
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.scene_builder import BuiltScene

#: An object seen with fewer points than this is not seen.
MIN_POINTS = 20
#: A target point asking for no more than these parts (and for the opening or the centre)
#: asks for where the held object goes in a container.
PLACE_PARTS = frozenset({"opening", "centre", "top", "bottom", "base"})


def evidence_note(evidence: KeypointEvidence) -> str:
    """One line of the trace: how a keypoint was found, and what was dropped."""
    steps = " -> ".join(f"{why} ({count})" for why, count in evidence.steps) or "every point"
    line = f"{evidence.label}: {steps}"
    return line + "".join(f"; warning: {w}" for w in evidence.warnings)


def geometry_of(cloud: ColouredCloud) -> ObjectGeometry:
    """The geometry the compiler reads: the cloud's points and their dimensions."""
    return ObjectGeometry(cloud.name, cloud.points, object_dimensions(cloud.points))


class OracleGrounder:
    """Grounds steps on `scene`'s true geometry (see the module docstring)."""

    name = "oracle"

    def __init__(self, scene: BuiltScene, table_height: float,
                 max_opening_m: float = 0.1) -> None:
        self.scene = scene
        self.table_height = table_height
        self.resolver = KeypointResolver(max_opening_m)
        # Per object, the tool's plan offset [m] from its footprint's centre at its grasp.
        self.grips: dict[str, np.ndarray] = {}

    def clouds(self) -> dict[str, ColouredCloud]:
        """Every scene object's cloud now, by scene id."""
        return {i.id: sample_cloud(self.scene, i) for i in self.scene.instances}

    def ground(self, request: GroundingRequest, observation: Observation | None,
               state: object) -> Grounding:
        """Keypoints whose role has no object in this step (a lift's target point) are
        left out: the step's mode does not use them.

        Raises: GroundingFailed: a role's object shows fewer than MIN_POINTS points, or a
            keypoint no point of its object answers (`KeypointUnresolved`)."""
        clouds = self.clouds()
        geometry: dict[str, ObjectGeometry] = {}
        for name, cloud in clouds.items():
            if len(cloud) >= MIN_POINTS:
                geometry[name] = geometry_of(cloud)
        for role, wanted in (("held", request.held), ("target", request.target)):
            if wanted is not None and wanted not in geometry:
                raise GroundingFailed(request.index, f"the {role} object '{wanted}'",
                                      f"fewer than {MIN_POINTS} points of it are seen")
        held = geometry.get(request.held) if request.held else None
        target = geometry.get(request.target) if request.target else None
        contract = request.contract_shown()
        roles = {"held": request.held, "target": request.target}
        metadata = request.artifact["metadata"]
        # Press(target) acts on its target, filled as its object: the names the contract's
        # descriptions use for each role's object.
        said = {"held": metadata.get("object"), "target": metadata.get("target")}
        if request.held is None:
            said = {"held": None, "target": metadata.get("object")}
        try:
            resolved = self.resolver.resolve(
                contract["keypoints"],
                {role: clouds[i] for role, i in roles.items() if i is not None},
                {role: [name] for role, name in said.items() if name},
                said["target"], NormalConstraint.from_contract(contract),
                {i: c.points for i, c in clouds.items()})
        except KeypointUnresolved as error:
            raise GroundingFailed(request.index, f"keypoint {error.label}", error.why) from None
        self._remember_grip(request, resolved, clouds)
        keypoints = [r.keypoint for r in resolved]
        notes = tuple(evidence_note(r.evidence) for r in resolved)
        if _puts_in(request, contract, self.resolver.words.default("target_point")):
            keypoints, notes = self._on_free_floor(request, keypoints, notes, clouds)
        step = GroundedStep(
            index=request.index,
            skill=request.atomic.skill,
            mode=request.atomic.mode,
            artifact=request.artifact,
            artifact_hash=content_hash(dict(request.artifact)),
            keypoints=tuple(keypoints),
            held=held,
            target=target,
            obstacles=tuple(g for i, g in geometry.items()
                            if i not in (request.held, request.target)),
            table_height=self.table_height,
        )
        return Grounding(step, self.name, notes)

    def _remember_grip(self, request: GroundingRequest, resolved: list[ResolvedKeypoint],
                       clouds: Mapping[str, ColouredCloud]) -> None:
        """After a grasp of the held object: where the tool (between the contacts) sits
        from its footprint's centre, in plan."""
        points = {r.keypoint.label: r.keypoint.position for r in resolved}
        if request.held is None or not {"grasp_left", "grasp_right"} <= set(points):
            return
        middle = (points["grasp_left"] + points["grasp_right"]) / 2
        centre = footprint_of(request.held, clouds[request.held].points).centre
        self.grips[request.held] = np.asarray(middle[:2] - centre)

    def _on_free_floor(self, request: GroundingRequest, keypoints: list[GroundedKeypoint],
                       notes: tuple[str, ...], clouds: Mapping[str, ColouredCloud]
                       ) -> tuple[list[GroundedKeypoint], tuple[str, ...]]:
        """The target point moved over the free floor of a container target, at the same
        height (the opening's), facing up; unchanged where the target has no hollow.

        Where no spot fits, the point stays over the opening's centre, said as a warning:
        the held object goes onto what is there (two bricks in a cup too narrow for both
        side by side) or bends in (a rope longer than the box).

        Raises: GroundingFailed: the held object is wider across its narrow side than the
            container's floor is across its narrowest: it cannot go in at all."""
        assert request.held is not None and request.target is not None
        floor = container_floor(clouds[request.target])
        index = next((k for k, p in enumerate(keypoints) if p.label == "target_point"), None)
        if floor is None or index is None:
            return keypoints, notes
        held = footprint_of(request.held, clouds[request.held].points,
                            self.grips.get(request.held))
        others = {i: c.points for i, c in clouds.items()
                  if i not in (request.held, request.target) and len(c) >= MIN_POINTS}
        try:
            spot = choose_spot(floor, held, others)
        except NoFreeFloor as full:
            # Too narrow even across its floor: it cannot go in at all. Anything else goes
            # in over the centre: onto what is there, or a rope longer than the box, bending.
            narrowest = float(np.ptp(floor.cells, axis=0).min()) + floor.cell
            if held.width > narrowest:
                raise GroundingFailed(
                    request.index, "keypoint target_point",
                    f"'{request.held}' is {1000 * held.width:.0f} mm across its narrow side, "
                    f"wider than the {1000 * narrowest:.0f} mm of '{request.target}''s floor"
                ) from None
            return keypoints, (*notes, f"target_point: warning: {full.why}; let go over the "
                               "opening's centre")
        position = np.array([*spot.tool, float(keypoints[index].position[2])])
        keypoints = list(keypoints)
        keypoints[index] = GroundedKeypoint("target_point", position, np.array([0.0, 0.0, 1.0]))
        return keypoints, (*notes, f"target_point: {spot.note(request.target)}")


def _puts_in(request: GroundingRequest, contract: Mapping[str, object], default: str) -> bool:
    """A MoveTo over a target that a Release follows, whose target point asks for the
    target's opening or centre and nothing else (no side, relation, height or colour)."""
    atomic = request.atomic
    if (atomic.skill != "MoveTo" or atomic.mode != "above" or request.held is None
            or request.target is None
            or not any(d.startswith("Release") for d in atomic.downstream)):
        return False
    keypoints = contract.get("keypoints")
    entry = keypoints.get("target_point") if isinstance(keypoints, Mapping) else None
    if not isinstance(entry, Mapping) or entry.get("role") != "target":
        return False
    query = parse_description("target_point", str(entry.get("description", "")))
    if not query.says_something:
        query = parse_description("target_point", default)
    return (bool({"opening", "centre"} & set(query.parts)) and set(query.parts) <= PLACE_PARTS
            and not query.relations and query.height is None and query.reference is None
            and query.colour is None)
