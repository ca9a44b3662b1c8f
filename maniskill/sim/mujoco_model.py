"""The robot's MJCF loaded in MuJoCo: joint positions by name and forward kinematics.

Bodies and sites carry the URDF's link and frame names, so `frame_pose` answers for the
same names as `RobotModel.frame_pose`; `camera_pose` reports a MuJoCo camera as its
optical frame (z forward, x right, y down) through `flip_optical_mujoco`.
"""

from collections.abc import Iterable, Mapping
from pathlib import Path

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np
from numpy.typing import NDArray

from maniskill.robot.camera_convention import flip_optical_mujoco
from maniskill.robot.errors import RobotFileError, UnknownFrameError, UnknownJointError
from maniskill.robot.pose import Pose
from maniskill.robot.robot_spec import load_robot_spec

WORLD = "world"
_MOVING = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))


class MujocoRobot:
    """A MuJoCo model and its state. Not frozen: `data` is the simulation state."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData | None = None) -> None:
        self.model = model
        self.data = mujoco.MjData(model) if data is None else data
        self.joint_names = tuple(
            model.joint(i).name for i in range(model.njnt) if int(model.jnt_type[i]) in _MOVING)
        self._bodies = {model.body(i).name: i for i in range(model.nbody)}
        self._sites = {model.site(i).name: i for i in range(model.nsite)}
        self._cameras = {model.camera(i).name: i for i in range(model.ncam)}
        self._geom_masks: dict[tuple[tuple[str, ...], tuple[str, ...]],
                               tuple[NDArray[np.bool_], NDArray[np.bool_]]] = {}

    @classmethod
    def from_file(cls, path: Path) -> "MujocoRobot":
        """Loads an MJCF file (the robot's, or a scene that contains it).

        Raises:
            RobotFileError: the file is missing or MuJoCo cannot compile it.
        """
        if not path.is_file():
            raise RobotFileError(path, "", "missing; generate it with "
                                 "`python -m maniskill.robot.description_builder`")
        try:
            model = mujoco.MjModel.from_xml_path(str(path))
        except ValueError as error:
            raise RobotFileError(path, "", f"MuJoCo cannot load it: {error}") from None
        return cls(model)

    @classmethod
    def load(cls, robot_dir: Path | None = None) -> "MujocoRobot":
        """The robot's generated MJCF (default: the shipped R1-Lite), at its home keyframe.

        Raises:
            RobotFileError: robot.yaml, facts.yaml or the MJCF is missing or malformed.
        """
        robot = cls.from_file(load_robot_spec(robot_dir).mjcf_path)
        robot.reset("home")
        return robot

    @property
    def body_names(self) -> tuple[str, ...]:
        """Every body but the world."""
        return tuple(name for name in self._bodies if name != WORLD)

    @property
    def site_names(self) -> tuple[str, ...]:
        """Every site (tool-centre points, optical frames, …)."""
        return tuple(self._sites)

    @property
    def camera_names(self) -> tuple[str, ...]:
        """Every camera."""
        return tuple(self._cameras)

    def reset(self, keyframe: str | None = None) -> None:
        """Resets the state (to keyframe `keyframe` when given) and runs forward kinematics.

        Raises:
            UnknownFrameError: no such keyframe.
        """
        keys = [self.model.key(i).name for i in range(self.model.nkey)]
        if keyframe is None:
            mujoco.mj_resetData(self.model, self.data)
        elif keyframe in keys:
            mujoco.mj_resetDataKeyframe(self.model, self.data, keys.index(keyframe))
        else:
            raise UnknownFrameError(keyframe, keys, kind="keyframe")
        self.forward()

    def _joint(self, name: str) -> int:
        if name not in self.joint_names:
            raise UnknownJointError(name, self.joint_names)
        return int(self.model.joint(name).id)

    def joint_range(self, name: str) -> tuple[float, float]:
        """The joint's position limits [rad or m].

        Raises:
            UnknownJointError: no such hinge or slide joint.
        """
        low, high = self.model.jnt_range[self._joint(name)]
        return float(low), float(high)

    def joint_position(self, name: str) -> float:
        """The joint's current position [rad or m].

        Raises:
            UnknownJointError: no such hinge or slide joint.
        """
        return float(self.data.qpos[self.model.jnt_qposadr[self._joint(name)]])

    def set_joint_positions(self, positions: Mapping[str, float]) -> None:
        """Sets joint positions [rad or m] by name (others unchanged), then runs FK.

        Raises:
            UnknownJointError: a name that is not a hinge or slide joint of the model.
        """
        addresses = [(self.model.jnt_qposadr[self._joint(name)], float(value))
                     for name, value in positions.items()]
        for address, value in addresses:
            self.data.qpos[address] = value
        self.forward()

    def forward(self) -> None:
        """Recomputes positions of bodies, sites and cameras from `data.qpos`."""
        mujoco.mj_fwdPosition(self.model, self.data)

    def contact_force(self, bodies: Iterable[str], others: Iterable[str]) -> float:
        """The summed normal force [N] of the contacts now between a geom of `bodies` and
        one of `others` (body names); a flex's contacts (a cloth's vertices) are no geom's."""
        count = int(self.data.ncon)
        if count == 0:
            return 0.0
        # Every period of the control loop asks: per geom, whether it belongs to either set
        # (looked up once per pair of sets), then the contacts' pairs without a Python loop.
        key = (tuple(bodies), tuple(others))
        if key not in self._geom_masks:
            first, second = (
                np.isin(self.model.geom_bodyid, [self._bodies[name] for name in names])
                for names in key)
            self._geom_masks[key] = (first, second)
        first, second = self._geom_masks[key]
        g1, g2 = self.data.contact.geom1[:count], self.data.contact.geom2[:count]
        # A flex's contacts (a cloth's) have no geom: -1, which would index the last geom's
        # body (the table's) and count a finger on the cloth as a finger on the table.
        pairs = ((first[g1] & second[g2]) | (second[g1] & first[g2])) & (g1 >= 0) & (g2 >= 0)
        force = np.zeros(6)
        total = 0.0
        for k in np.flatnonzero(pairs):
            mujoco.mj_contactForce(self.model, self.data, int(k), force)
            total += abs(float(force[0]))  # the contact frame's x is its normal
        return total

    def _world_pose(self, name: str) -> Pose:
        if name == WORLD:
            return Pose(WORLD, WORLD, np.zeros(3), np.eye(3))
        if name in self._bodies:
            i = self._bodies[name]
            return Pose(name, WORLD, self.data.xpos[i].copy(),
                        self.data.xmat[i].reshape(3, 3).copy())
        if name in self._sites:
            i = self._sites[name]
            return Pose(name, WORLD, self.data.site_xpos[i].copy(),
                        self.data.site_xmat[i].reshape(3, 3).copy())
        raise UnknownFrameError(name, (*self._bodies, *self._sites), kind="body or site")

    def _relative(self, pose: Pose, reference: str) -> Pose:
        if reference == WORLD:
            return pose
        return self._world_pose(reference).inverse().compose(pose)

    def frame_pose(self, name: str, reference: str = WORLD) -> Pose:
        """The pose of body or site `name` in body or site `reference` (default: the world).

        Raises:
            UnknownFrameError: either name is neither a body nor a site.
        """
        return self._relative(self._world_pose(name), reference)

    def camera_pose(self, name: str, reference: str = WORLD) -> Pose:
        """The optical frame (z forward, x right, y down) of camera `name` in `reference`.

        Raises:
            UnknownFrameError: no such camera, or `reference` is neither a body nor a site.
        """
        if name not in self._cameras:
            raise UnknownFrameError(name, self._cameras, kind="camera")
        i = self._cameras[name]
        rotation = flip_optical_mujoco(self.data.cam_xmat[i].reshape(3, 3))
        return self._relative(Pose(name, WORLD, self.data.cam_xpos[i].copy(), rotation),
                              reference)
