"""The vendor's kinematic facts (`robots/<robot>/facts.yaml`) as one flat kinematic tree.

The facts file describes the torso, one arm chain (used for both sides), the gripper and
the camera mounts compactly; `load_facts` expands it into `JointFact`s, parent before
child, with the link masses. Both generated descriptions (URDF, MJCF) and the tests read
these records, so the two files cannot disagree with the facts.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from maniskill.robot.errors import RobotFileError
from maniskill.robot.yaml_node import YamlNode

JointType = Literal["revolute", "prismatic", "fixed"]
Vector3 = tuple[float, float, float]
#: The robot's two arms, by side: every per-arm name (`left_tcp`, `right_arm`) starts with one.
ARM_SIDES = ("left", "right")


@dataclass(frozen=True)
class JointFact:
    """One joint: its origin in the parent link [m, rad (URDF rpy)], axis and motor limits.

    `lower`/`upper` [rad or m], `velocity` [rad/s or m/s] and `effort` [N·m or N] are
    the URDF's hard (motor) limits; all four are 0 for a fixed joint.
    """

    name: str
    type: JointType
    parent: str
    child: str
    xyz: Vector3
    rpy: Vector3
    axis: Vector3 = (0.0, 0.0, 1.0)
    lower: float = 0.0
    upper: float = 0.0
    velocity: float = 0.0
    effort: float = 0.0

    @property
    def moves(self) -> bool:
        """Whether the joint has a degree of freedom."""
        return self.type != "fixed"


@dataclass(frozen=True)
class WheelFact:
    """A (fixed) wheel of the mobile base: steering origin in base_link [m], axle drop [m]."""

    steer_joint: str
    wheel_joint: str
    origin: Vector3
    drop_z: float

    @property
    def axle(self) -> Vector3:
        """The wheel axle centre in base_link [m]."""
        return self.origin[0], self.origin[1], self.origin[2] + self.drop_z


@dataclass(frozen=True)
class RobotFacts:
    """The expanded facts: the tree (parent before child), masses [kg], wheels, source file."""

    path: Path
    robot: str
    base_link: str
    joints: tuple[JointFact, ...]
    masses: dict[str, float]
    wheels: tuple[WheelFact, ...]

    @property
    def links(self) -> tuple[str, ...]:
        """Every link, the base first, then in joint order."""
        return (self.base_link, *(joint.child for joint in self.joints))

    @property
    def moving_joints(self) -> tuple[JointFact, ...]:
        """The joints with a degree of freedom, in tree order."""
        return tuple(joint for joint in self.joints if joint.moves)

    def joint(self, name: str) -> JointFact:
        """The joint `name`.

        Raises:
            KeyError: no such joint (a bug in the caller: names come from these facts).
        """
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise KeyError(name)

    def children(self, link: str) -> tuple[JointFact, ...]:
        """The joints whose parent is `link`, in tree order."""
        return tuple(joint for joint in self.joints if joint.parent == link)


def _vec3(node: YamlNode) -> Vector3:
    x, y, z = node.vector(3)
    return x, y, z


def _moving(node: YamlNode, name: str, parent: str, child: str, rpy: Vector3) -> JointFact:
    kind = node.get("type", "revolute").text(("revolute", "prismatic"))
    lower, upper = node["lower"].number(), node["upper"].number()
    if lower >= upper:
        raise node["upper"].fail(f"upper limit {upper:g} is not above lower limit {lower:g}")
    joint_type: JointType = "prismatic" if kind == "prismatic" else "revolute"
    return JointFact(
        name=name, type=joint_type, parent=parent, child=child, xyz=_vec3(node["xyz"]),
        rpy=rpy, axis=_vec3(node["axis"]), lower=lower, upper=upper,
        velocity=node["velocity"].positive(), effort=node["effort"].positive(),
    )


def _fixed(node: YamlNode, name: str, parent: str, child: str) -> JointFact:
    return JointFact(name, "fixed", parent, child, _vec3(node["xyz"]), _vec3(node["rpy"]))


def _camera_link(joint_name: str) -> str:
    return joint_name.removesuffix("_joint") + "_link"


def load_facts(path: Path) -> RobotFacts:
    """Reads a facts file and expands both arms, grippers and camera mounts.

    Link names: torso links as given; `{side}_arm_base_link`, `{side}_arm_link1..6`,
    `{side}_gripper_link`, `{side}_gripper_finger_link1/2`; camera mounts are named after
    their joint (`camera_head_left_joint` → `camera_head_left_link`, `{side}_D405_link`).

    Raises:
        RobotFileError: the file is missing or a field is missing or malformed.
    """
    root = YamlNode.load(path)
    base = root["base_link"].text()
    joints: list[JointFact] = []
    masses: dict[str, float] = {base: root["mass_base_kg"].positive()}
    for node in root["torso"].sequence():
        name, parent, child = node["name"].text(), node["parent"].text(), node["child"].text()
        joints.append(_moving(node, name, parent, child, _vec3(node["rpy"])))
        masses[child] = node["child_mass"].positive()
    torso_top = joints[-1].child if joints else base
    for node in root["head_cameras"].sequence():
        name = node["name"].text()
        joints.append(_fixed(node, name, torso_top, _camera_link(name)))
    arm_chain = root["arm_chain"].sequence()
    gripper = root["gripper"]
    mount = gripper["mount"]
    wrist = root["wrist_camera"]
    for side in ARM_SIDES:
        arm_base = root["arm_bases"][side]
        base_link = f"{side}_arm_base_link"
        joints.append(
            _fixed(arm_base, arm_base["joint"].text(), arm_base["parent"].text(), base_link)
        )
        parent = base_link
        for index, node in enumerate(arm_chain, start=1):
            child = f"{side}_arm_link{index}"
            joints.append(
                _moving(node, f"{side}_{node['name'].text()}", parent, child,
                        _vec3(node["rpy"]))
            )
            masses[child] = node["child_mass"].positive()
            parent = child
        gripper_link = f"{side}_gripper_link"
        joints.append(_fixed(mount, f"{side}_{mount['joint'].text()}",
                             f"{side}_{mount['parent'].text()}", gripper_link))
        masses[gripper_link] = mount["mass"].positive()
        for index, node in enumerate(gripper["fingers"].sequence(2), start=1):
            child = f"{side}_gripper_finger_link{index}"
            joints.append(_moving(node, f"{side}_{node['name'].text()}", gripper_link, child,
                                  (0.0, 0.0, 0.0)))
            masses[child] = node["mass"].positive()
        camera_joint = f"{side}_{wrist['joint'].text()}"
        joints.append(_fixed(wrist, camera_joint, f"{side}_{wrist['parent'].text()}",
                             _camera_link(camera_joint)))
    wheels = tuple(
        WheelFact(node["steer"].text(), node["wheel"].text(), _vec3(node["origin_xyz"]),
                  node["wheel_drop_z"].number())
        for node in root["wheels"].sequence()
    )
    known = {base}
    for index, joint in enumerate(joints):
        if joint.parent not in known:
            raise RobotFileError(path, "", f"joint '{joint.name}' has parent '{joint.parent}' "
                                 f"that no earlier joint creates (joint #{index + 1})")
        known.add(joint.child)
    return RobotFacts(path, root["robot"].text(), base, tuple(joints), masses, wheels)
