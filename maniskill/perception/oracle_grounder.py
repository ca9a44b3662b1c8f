"""The `oracle` grounder: exact coloured clouds sampled from the simulated world's true
geometry (`sim/geom_cloud`), then the same keypoint placement every grounder uses.

It differs from perception in sensing only: it never reads part names or poses, only the
surfaces as they are now. Only the MuJoCo backend can offer it.
"""

from maniskill.artifacts.hashing import content_hash
from maniskill.compile.grounded_step import GroundedStep, ObjectGeometry
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.grounder import (
    STAND_IN_PLACEMENT,
    Grounding,
    GroundingFailed,
    GroundingRequest,
)
from maniskill.perception.object_dimensions import object_dimensions
from maniskill.perception.observation import Observation
from maniskill.perception.synthetic_grounding import keypoints_for
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.scene_builder import BuiltScene

#: An object seen with fewer points than this is not seen.
MIN_POINTS = 20


def geometry_of(cloud: ColouredCloud) -> ObjectGeometry:
    """The geometry the compiler reads: the cloud's points and their dimensions."""
    return ObjectGeometry(cloud.name, cloud.points, object_dimensions(cloud.points))


class OracleGrounder:
    """Grounds steps on `scene`'s true geometry (see the module docstring)."""

    name = "oracle"

    def __init__(self, scene: BuiltScene, table_height: float) -> None:
        self.scene = scene
        self.table_height = table_height

    def clouds(self) -> dict[str, ColouredCloud]:
        """Every scene object's cloud now, by scene id."""
        return {i.id: sample_cloud(self.scene, i) for i in self.scene.instances}

    def ground(self, request: GroundingRequest, observation: Observation | None,
               state: object) -> Grounding:
        """Keypoints whose role has no object in this step (a lift's target point) are
        left out: the step's mode does not use them.

        Raises: GroundingFailed: a role's object shows fewer than MIN_POINTS points."""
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
        keypoints = keypoints_for(request.contract_shown(), held, target)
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
        return Grounding(step, self.name, (STAND_IN_PLACEMENT,))
