"""The `oracle` grounder: exact coloured clouds sampled from the simulated world's true
geometry (`sim/geom_cloud`), then the keypoint resolver every grounder uses
(`perception/keypoint_resolver`): the contract's descriptions answered on the clouds.

It differs from perception in sensing only: it never reads part names or poses, only the
surfaces as they are now. Only the MuJoCo backend can offer it.
"""

from maniskill.artifacts.hashing import content_hash
from maniskill.compile.grounded_step import GroundedStep, ObjectGeometry
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.grounder import Grounding, GroundingFailed, GroundingRequest
from maniskill.perception.keypoint_resolver import (
    KeypointEvidence,
    KeypointResolver,
    KeypointUnresolved,
)
from maniskill.perception.normal_constraint import NormalConstraint
from maniskill.perception.object_dimensions import object_dimensions
from maniskill.perception.observation import Observation
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.scene_builder import BuiltScene

#: An object seen with fewer points than this is not seen.
MIN_POINTS = 20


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
                said["target"], NormalConstraint.from_contract(contract))
        except KeypointUnresolved as error:
            raise GroundingFailed(request.index, f"keypoint {error.label}", error.why) from None
        keypoints = [r.keypoint for r in resolved]
        notes = tuple(evidence_note(r.evidence) for r in resolved)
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
