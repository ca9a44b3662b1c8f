"""The robot model and its forward kinematics: the project's only Pinocchio import.

`load_robot_model()` reads robot.yaml (with its facts) and the generated URDF, checks
that the two agree, and returns a `RobotModel`: joint names in configuration order,
groups, hard and operating limits, the home configuration, and the pose in base_link of
any frame (links, tool-centre points, camera optical frames).
"""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import coal  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
import pinocchio  # type: ignore[import-not-found, import-untyped, unused-ignore]
from numpy.typing import NDArray

from maniskill.read_only_array import read_only_array
from maniskill.robot.camera_spec import CameraSpec
from maniskill.robot.errors import (
    ConfigurationError,
    RobotFileError,
    UnknownFrameError,
    UnknownGroupError,
    UnknownJointError,
)
from maniskill.robot.operating_limits import HardLimits
from maniskill.robot.pose import Pose
from maniskill.robot.robot_spec import RobotSpec, load_robot_spec
from maniskill.robot.scene_geometry import (
    CarriedBox,
    ObstacleBox,
    SceneContact,
    SceneGeometry,
    nearest_per_pair,
)

Vector = NDArray[np.float64]
Configuration = Vector | Mapping[str, float]


@dataclass(frozen=True)
class RobotModel:
    """A loaded robot. Configurations are arrays in `joint_names` order [rad or m], or
    mappings joint name → value (the joints left out take their home value)."""

    spec: RobotSpec
    urdf_path: Path
    joint_names: tuple[str, ...]
    hard_limits: dict[str, HardLimits]
    frame_names: tuple[str, ...]
    home: Vector = field(repr=False)
    _pin_model: Any = field(repr=False, compare=False)
    _pin_data: Any = field(repr=False, compare=False)
    _frame_ids: dict[str, int] = field(repr=False, compare=False)
    _geometry: Any = field(repr=False, compare=False)
    _geometry_data: Any = field(repr=False, compare=False)
    _pair_links: tuple[tuple[str, str], ...] = field(repr=False, compare=False)
    # Per arm, a copy of the collision data with only the pairs that have a link of it.
    _arm_data: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    @property
    def base_link(self) -> str:
        """The frame every pose is expressed in."""
        return self.spec.base_link

    @property
    def lower(self) -> Vector:
        """Hard lower position limits [rad or m], in `joint_names` order."""
        return read_only_array([self.hard_limits[name].lower for name in self.joint_names])

    @property
    def upper(self) -> Vector:
        """Hard upper position limits [rad or m], in `joint_names` order."""
        return read_only_array([self.hard_limits[name].upper for name in self.joint_names])

    def index(self, joint: str) -> int:
        """The position of `joint` in a configuration array.

        Raises:
            UnknownJointError: no such joint.
        """
        try:
            return self.joint_names.index(joint)
        except ValueError:
            raise UnknownJointError(joint, self.joint_names) from None

    def group(self, name: str) -> tuple[str, ...]:
        """The joints of group `name` (torso, left_arm, …), in command order.

        Raises:
            UnknownGroupError: no such group.
        """
        return self.spec.group(name)

    def group_indices(self, name: str) -> tuple[int, ...]:
        """The configuration indices of group `name`'s joints, in command order.

        Raises:
            UnknownGroupError: no such group.
        """
        return tuple(self.index(joint) for joint in self.group(name))

    def operating_velocity(self, joint: str) -> float:
        """The joint's operating velocity limit [rad/s or m/s] (speed scale applied).

        Raises:
            UnknownJointError: no such joint.
        """
        return self.spec.operating_limits.velocity(self._group_of(joint))

    def operating_acceleration(self, joint: str) -> float:
        """The joint's operating acceleration limit [rad/s² or m/s²] (speed scale applied).

        Raises:
            UnknownJointError: no such joint.
        """
        return self.spec.operating_limits.acceleration(self._group_of(joint))

    def operating_position_limits(self, joint: str) -> tuple[float, float]:
        """The joint's position range [rad or m] less the operating margin (revolute only).

        Raises:
            UnknownJointError: no such joint.
        """
        self.index(joint)
        hard = self.hard_limits[joint]
        margin = 0.0 if self._is_prismatic(joint) else self.spec.operating_limits.position_margin
        return hard.lower + margin, hard.upper - margin

    def configuration(self, values: Configuration | None = None) -> Vector:
        """A full configuration array: `values` (array or mapping) over the home pose.

        Raises:
            ConfigurationError: an array of the wrong length, or a value that is not finite.
            UnknownJointError: a mapping names a joint the model does not have.
        """
        if values is None:
            return self.home.copy()
        if isinstance(values, Mapping):
            q = self.home.copy()
            for joint, value in values.items():
                q[self.index(joint)] = float(value)
        else:
            q = np.array(values, dtype=float).reshape(-1)
            if q.shape != (len(self.joint_names),):
                raise ConfigurationError(
                    f"a configuration has {len(self.joint_names)} values, got {q.size}",
                    self.joint_names)
        if not np.all(np.isfinite(q)):
            bad = [self.joint_names[i] for i in np.flatnonzero(~np.isfinite(q))]
            raise ConfigurationError(f"not finite: {', '.join(bad)}", self.joint_names)
        return q

    def _read(self, values: Configuration) -> Vector:
        """`configuration(values)` for the kinematics calls: an array that already is one
        (float, the right length, finite) is used as it is, not copied (nothing here writes
        to it)."""
        if (
            type(values) is np.ndarray
            and values.dtype == np.float64
            and values.shape == self.home.shape
            and np.isfinite(values).all()
        ):
            return values
        return self.configuration(values)

    def within_limits(self, q: Configuration, tolerance: float = 0.0) -> bool:
        """Whether every joint is inside its hard limits (± `tolerance` [rad or m]).

        Raises:
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        values = self.configuration(q)
        return bool(np.all(values >= self.lower - tolerance)
                    and np.all(values <= self.upper + tolerance))

    def frame_pose(self, q: Configuration, frame: str) -> Pose:
        """The pose of `frame` in base_link at configuration `q`.

        Raises:
            UnknownFrameError: no such frame (the known frames listed).
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        if frame not in self._frame_ids:
            raise UnknownFrameError(frame, self.frame_names)
        pinocchio.forwardKinematics(self._pin_model, self._pin_data, self._read(q))
        placement = pinocchio.updateFramePlacement(
            self._pin_model, self._pin_data, self._frame_ids[frame])
        return Pose(frame, self.base_link, placement.translation.copy(),
                    placement.rotation.copy())

    def frame_pose_and_jacobian(self, q: Configuration, frame: str) -> tuple[Pose, Vector]:
        """`frame_pose` and `frame_jacobian` at `q`, from one kinematics pass (for IK).

        Raises:
            UnknownFrameError: no such frame.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        jacobian = self.frame_jacobian(q, frame)  # runs the forward kinematics
        placement = pinocchio.updateFramePlacement(
            self._pin_model, self._pin_data, self._frame_ids[frame])
        pose = Pose(frame, self.base_link, placement.translation.copy(),
                    placement.rotation.copy())
        return pose, jacobian

    def frame_poses(self, q: Configuration, frames: Iterable[str] | None = None
                    ) -> dict[str, Pose]:
        """The poses in base_link of `frames` (default: every frame) at configuration `q`.

        Raises:
            UnknownFrameError: a frame the model does not have.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        names = self.frame_names if frames is None else tuple(frames)
        for name in names:
            if name not in self._frame_ids:
                raise UnknownFrameError(name, self.frame_names)
        pinocchio.framesForwardKinematics(self._pin_model, self._pin_data, self._read(q))
        poses = {}
        for name in names:
            placement = self._pin_data.oMf[self._frame_ids[name]]
            poses[name] = Pose(name, self.base_link, placement.translation.copy(),
                               placement.rotation.copy())
        return poses

    def frame_jacobian(self, q: Configuration, frame: str) -> Vector:
        """The 6 x n Jacobian of `frame` at `q`: rows (linear [m/rad or 1], angular [1 or
        rad/m]) of the frame origin's velocity in base_link axes, columns in `joint_names`
        order.

        Raises:
            UnknownFrameError: no such frame.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        if frame not in self._frame_ids:
            raise UnknownFrameError(frame, self.frame_names)
        jacobian: Vector = pinocchio.computeFrameJacobian(
            self._pin_model, self._pin_data, self._read(q), self._frame_ids[frame],
            pinocchio.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        return jacobian

    def tcp_pose(self, q: Configuration, side: str) -> Pose:
        """The pose of the `side` ("left"/"right") gripper's tool-centre point in base_link.

        Raises:
            UnknownGroupError: no such side.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        return self.frame_pose(q, self.spec.gripper(side).tcp.name)

    def camera(self, name: str) -> CameraSpec:
        """The camera `name` (its mount, optical frame and intrinsics).

        Raises:
            UnknownGroupError: no such camera.
        """
        return self.spec.camera(name)

    def camera_pose(self, q: Configuration, camera: str) -> Pose:
        """The pose of camera `camera`'s optical frame (z forward, x right, y down) in base_link.

        Raises:
            UnknownGroupError: no such camera.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        return self.frame_pose(q, self.camera(camera).optical_frame)

    def park_position(self, arm: str) -> Vector:
        """Where the idle `arm` ("left"/"right") waits: its 6 joints [rad] (robot.yaml `park`).

        Raises:
            UnknownGroupError: no such arm.
        """
        return read_only_array([self.spec.park[joint] for joint in self.group(f"{arm}_arm")])

    @staticmethod
    def rotation_log(rotation: Vector) -> Vector:
        """The rotation vector [rad] (axis times angle) of a 3x3 rotation matrix (SO(3) log)."""
        result: Vector = pinocchio.log3(np.asarray(rotation, dtype=float))
        return result

    def self_collisions(self, q: Configuration, moving: str | None = None
                        ) -> tuple[tuple[str, str], ...]:
        """The pairs of robot.yaml's `collision_pairs` whose shapes touch at `q`, sorted;
        with `moving` ("left"/"right"), only the pairs with a link of that arm (when only it
        moves, the others stay as they were).

        Uses the URDF's collision shapes (the same primitives as the MJCF's geoms).

        Raises:
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        q = self._read(q)
        data = self._geometry_data if moving is None else self._arm_collision_data(moving)
        # Stop at the first collision for the common, collision-free answer; list them all
        # only when there is one.
        if not pinocchio.computeCollisions(self._pin_model, self._pin_data, self._geometry,
                                           data, q, True):
            return ()
        pinocchio.computeCollisions(self._pin_model, self._pin_data, self._geometry, data, q,
                                    False)
        active = data.activeCollisionPairs
        touching = {self._pair_links[k] for k, result in enumerate(data.collisionResults)
                    if active[k] and result.isCollision()}
        return tuple(sorted(touching))

    def _arm_collision_data(self, arm: str) -> Any:
        if arm not in self._arm_data:
            if arm not in self.spec.grippers:
                raise ValueError(f"unknown arm {arm!r}; known: {', '.join(self.spec.grippers)}")
            data = self._geometry.createData()
            prefix = f"{arm}_"
            for k, (a, b) in enumerate(self._pair_links):
                if not (a.startswith(prefix) or b.startswith(prefix)):
                    data.deactivateCollisionPair(k)
            self._arm_data[arm] = data
        return self._arm_data[arm]

    def link_boxes(self, q: Configuration, links: Iterable[str]) -> tuple[ObstacleBox, ...]:
        """The box collision shapes of `links` at `q`, in base_link (their other shapes
        left out).

        Raises:
            UnknownFrameError: a link the model does not have.
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        names = tuple(links)
        for name in names:
            if name not in self._frame_ids:
                raise UnknownFrameError(name, self.frame_names)
        pinocchio.forwardKinematics(self._pin_model, self._pin_data, self._read(q))
        boxes = []
        for shape in self._geometry.geometryObjects:
            link = str(self._pin_model.frames[shape.parentFrame].name)
            if link not in names or not isinstance(shape.geometry, coal.Box):
                continue
            placed = self._pin_data.oMi[shape.parentJoint] * shape.placement
            boxes.append(ObstacleBox(str(shape.name), np.array(placed.translation),
                                     np.array(shape.geometry.halfSide),
                                     np.array(placed.rotation)))
        return tuple(boxes)

    def scene_geometry(self, links: Iterable[str], obstacles: Iterable[ObstacleBox],
                       carried: Iterable[CarriedBox] = (), bystanders: Iterable[str] = ()
                       ) -> SceneGeometry:
        """The collision shapes of `links` (the URDF's) and of the `carried` boxes, each
        paired with every obstacle box, and the carried boxes also with the shapes of the
        `bystanders` links (the other arm, which the robot's own pairs do not cover for what
        this arm carries): build once, then call `scene_contacts` per sample.

        Raises:
            UnknownFrameError: a link or a carried box's frame the model does not have.
        """
        names, others = tuple(links), tuple(bystanders)
        for name in (*names, *others, *(box.frame for box in carried)):
            if name not in self._frame_ids:
                raise UnknownFrameError(name, self.frame_names)
        boxes, held = tuple(obstacles), tuple(carried)
        geometry = pinocchio.GeometryModel()
        owners: list[str] = []
        for shape in self._geometry.geometryObjects:
            link = str(self._pin_model.frames[shape.parentFrame].name)
            if link in names:
                geometry.addGeometryObject(shape.copy())
                owners.append(link)
        for box in held:
            frame_id = self._frame_ids[box.frame]
            frame = self._pin_model.frames[frame_id]
            local = pinocchio.SE3(np.array(box.rotation), np.array(box.centre))
            carried = (coal.Box(*(2.0 * box.half_extents)) if box.radius is None
                       else coal.Cylinder(box.radius, 2.0 * float(box.half_extents[2])))
            geometry.addGeometryObject(pinocchio.GeometryObject(
                box.name, frame.parentJoint, frame_id, frame.placement * local, carried))
            owners.append(box.name)
        first_obstacle = len(owners)
        for obstacle in boxes:
            shape = (coal.Box(*(2.0 * obstacle.half_extents)) if obstacle.radius is None
                     else coal.Cylinder(obstacle.radius, 2.0 * float(obstacle.half_extents[2])))
            geometry.addGeometryObject(pinocchio.GeometryObject(
                obstacle.name, 0, 0,
                pinocchio.SE3(np.array(obstacle.rotation), np.array(obstacle.centre)), shape))
        first_bystander = first_obstacle + len(boxes)
        bystander_links = []
        for shape in self._geometry.geometryObjects:
            link = str(self._pin_model.frames[shape.parentFrame].name)
            if link in others:
                geometry.addGeometryObject(shape.copy())
                bystander_links.append(link)
        pair_names = []
        for i, owner in enumerate(owners):
            for j, obstacle in enumerate(boxes):
                geometry.addCollisionPair(pinocchio.CollisionPair(i, first_obstacle + j))
                pair_names.append((owner, obstacle.name))
        for i in range(len(owners) - len(held), len(owners)):  # the carried boxes
            for j, link in enumerate(bystander_links):
                geometry.addCollisionPair(pinocchio.CollisionPair(i, first_bystander + j))
                pair_names.append((owners[i], link))
        return SceneGeometry(names, boxes, held, tuple(pair_names), geometry,
                             geometry.createData())

    def scene_contacts(self, q: Configuration, scene: SceneGeometry, margin: float = 0.0
                       ) -> tuple[SceneContact, ...]:
        """Every (link or carried box, obstacle) of `scene` closer than `margin` [m] at `q`,
        with the signed distance [m] (negative: overlapping), closest first.

        Raises:
            ConfigurationError, UnknownJointError: as `configuration`.
        """
        if not scene.pair_names:
            return ()
        data = scene._data
        if scene._margin[0] != margin:
            for request in data.collisionRequests:
                request.security_margin = margin
            scene._margin[0] = margin
        if not pinocchio.computeCollisions(self._pin_model, self._pin_data, scene._geometry,
                                           data, self._read(q), False):
            return ()
        contacts = []
        for k, result in enumerate(data.collisionResults):
            if result.isCollision():
                distance = pinocchio.computeDistance(scene._geometry, data, k).min_distance
                link, obstacle = scene.pair_names[k]
                contacts.append(SceneContact(link, obstacle, float(distance)))
        return nearest_per_pair(contacts)

    def _group_of(self, joint: str) -> str:
        self.index(joint)
        for group, joints in self.spec.groups.items():
            if joint in joints:
                return group
        raise UnknownGroupError(joint, self.spec.groups, kind="group of joint")

    def _is_prismatic(self, joint: str) -> bool:
        return self.spec.facts.joint(joint).type == "prismatic"


def _check_against_spec(spec: RobotSpec, joint_names: tuple[str, ...],
                        frames: set[str], urdf: Path) -> None:
    expected = tuple(joint.name for joint in spec.facts.moving_joints)
    wanted = {*spec.facts.links, *(frame.name for frame in
                                   (*spec.contact_frames, *(c.optical for c in spec.cameras)))}
    if set(joint_names) != set(expected) or not wanted <= frames:
        missing = sorted((set(expected) - set(joint_names)) | (wanted - frames))
        raise RobotFileError(urdf, "", "does not match facts.yaml and robot.yaml (missing: "
                             f"{', '.join(missing) or 'none'}); regenerate it with "
                             "`python -m maniskill.robot.description_builder`")


def _collision_geometry(spec: RobotSpec, model: Any, urdf: Path
                        ) -> tuple[Any, tuple[tuple[str, str], ...]]:
    """The URDF's collision shapes with one pinocchio CollisionPair per pair of shapes of
    each link pair in robot.yaml, and the link pair of each of those collision pairs."""
    try:
        geometry = pinocchio.buildGeomFromUrdf(model, str(urdf), pinocchio.GeometryType.COLLISION)
    except (RuntimeError, ValueError) as error:
        raise RobotFileError(urdf, "", f"Pinocchio cannot read its collision shapes: {error}"
                             ) from None
    shapes: dict[str, list[int]] = {}
    for index, shape in enumerate(geometry.geometryObjects):
        shapes.setdefault(str(model.frames[shape.parentFrame].name), []).append(index)
    pair_links = []
    for a, b in spec.collision_pairs:
        for i in shapes.get(a, []):
            for j in shapes.get(b, []):
                geometry.addCollisionPair(pinocchio.CollisionPair(i, j))
                pair_links.append((a, b))
    return geometry, tuple(pair_links)


def load_robot_model(robot_dir: Path | None = None) -> RobotModel:
    """Loads the robot in `robot_dir` (default: the shipped R1-Lite, robots/r1lite/).

    Raises:
        RobotFileError: robot.yaml, facts.yaml or the URDF is missing, malformed, or the
            URDF does not match the YAML files (regenerate it).
    """
    spec = load_robot_spec(robot_dir)
    urdf = spec.urdf_path
    if not urdf.is_file():
        raise RobotFileError(urdf, "", "missing; generate it with "
                             "`python -m maniskill.robot.description_builder`")
    try:
        model = pinocchio.buildModelFromUrdf(str(urdf))
    except (RuntimeError, ValueError) as error:
        raise RobotFileError(urdf, "", f"Pinocchio cannot read it: {error}") from None
    joint_names = tuple(str(name) for name in list(model.names)[1:])
    frame_ids = {str(frame.name): index for index, frame in enumerate(model.frames)
                 if frame.type == pinocchio.FrameType.BODY}
    _check_against_spec(spec, joint_names, set(frame_ids), urdf)
    hard = {}
    for name in joint_names:
        joint = spec.facts.joint(name)
        hard[name] = HardLimits(joint.lower, joint.upper, joint.velocity, joint.effort)
    geometry, pair_links = _collision_geometry(spec, model, urdf)
    order = [*spec.facts.links, *(f.name for f in spec.contact_frames),
             *(c.optical_frame for c in spec.cameras)]
    return RobotModel(
        spec=spec,
        urdf_path=urdf,
        joint_names=joint_names,
        hard_limits=hard,
        frame_names=tuple(order),
        home=read_only_array([spec.home[name] for name in joint_names]),
        _pin_model=model,
        _pin_data=model.createData(),
        _frame_ids={name: frame_ids[name] for name in order},
        _geometry=geometry,
        _geometry_data=geometry.createData(),
        _pair_links=pair_links,
    )
