"""`robots/<robot>/robot.yaml`: groups, home, grippers, limits, collision pairs, cameras.

`load_robot_spec` reads it together with the facts it names and checks the two against
each other, so every later stage can trust the names and numbers in a `RobotSpec`.
"""

from dataclasses import dataclass
from pathlib import Path

from maniskill.resources import data_dir
from maniskill.robot.camera_spec import CameraSpec
from maniskill.robot.control_spec import ControlSpec, FingerDrive, JointGains
from maniskill.robot.errors import RobotFileError, UnknownGroupError
from maniskill.robot.facts import ARM_SIDES, RobotFacts, load_facts
from maniskill.robot.frame_offset import FrameOffset
from maniskill.robot.geometry_spec import BoxSpec, FingerPadSpec, GeometrySpec
from maniskill.robot.gripper_spec import GripperSpec
from maniskill.robot.operating_limits import GroupRate, OperatingLimits
from maniskill.robot.yaml_node import YamlNode

ROBOT_FILE = "robot.yaml"


def default_robot_dir(robot: str = "r1lite") -> Path:
    """The folder of the shipped robot `robot` (`robots/<robot>/`)."""
    return data_dir("robots") / robot


@dataclass(frozen=True)
class Workspace:
    """The tabletop the home pose is made for: table top height above base_link [m], and
    where home holds the tool-centre points: height above the table [m], distance in front
    of base_link [m], distance to the side (+y left, -y right) [m]; and the box the
    tool-centre points must stay in."""

    table_height: float
    above_table: float
    in_front: float
    lateral: float
    #: The box [m] (lower xyz, upper xyz in base_link) the tool-centre points must stay in
    #: (`workspace.tcp_box`; unbounded when robot.yaml has none).
    tcp_box: tuple[tuple[float, float, float], tuple[float, float, float]] = (
        (-float("inf"),) * 3, (float("inf"),) * 3)


@dataclass(frozen=True)
class RobotSpec:
    """Everything robot.yaml says, checked against the facts (`facts`)."""

    path: Path
    robot: str
    facts: RobotFacts
    urdf_path: Path
    mjcf_path: Path
    groups: dict[str, tuple[str, ...]]
    home: dict[str, float]
    park: dict[str, float]  # arm joint -> where an idle arm waits [rad] (robot.yaml `park`)
    #: name -> torso joint values [rad] in the torso group's order (robot.yaml
    #: `torso_postures`; home's torso alone when robot.yaml has none), home's first.
    torso_postures: dict[str, tuple[float, ...]]
    workspace: Workspace
    grippers: dict[str, GripperSpec]
    operating_limits: OperatingLimits
    collision_pairs: tuple[tuple[str, str], ...]
    cameras: tuple[CameraSpec, ...]
    geometry: GeometrySpec
    control: ControlSpec

    @property
    def base_link(self) -> str:
        """The robot's base frame (REP-103: x forward, y left, z up)."""
        return self.facts.base_link

    @property
    def tcp_frames(self) -> tuple[FrameOffset, ...]:
        """The grippers' tool-centre point frames, left first."""
        return tuple(gripper.tcp for gripper in self.grippers.values())

    @property
    def contact_frames(self) -> tuple[FrameOffset, ...]:
        """Every gripper's contact frames (tool-centre point, fingertips), left first."""
        return tuple(f for gripper in self.grippers.values() for f in gripper.contact_frames)

    def group(self, name: str) -> tuple[str, ...]:
        """The joints of group `name`, in command order.

        Raises:
            UnknownGroupError: no such group.
        """
        if name not in self.groups:
            raise UnknownGroupError(name, self.groups)
        return self.groups[name]

    def gripper(self, side: str) -> GripperSpec:
        """The gripper on `side` ("left" or "right").

        Raises:
            UnknownGroupError: no such side.
        """
        if side not in self.grippers:
            raise UnknownGroupError(side, self.grippers, kind="gripper side")
        return self.grippers[side]

    def camera(self, name: str) -> CameraSpec:
        """The camera `name`.

        Raises:
            UnknownGroupError: no such camera (the known cameras listed).
        """
        for camera in self.cameras:
            if camera.name == name:
                return camera
        raise UnknownGroupError(name, (c.name for c in self.cameras), kind="camera")


def _offset(node: YamlNode, parent: str) -> FrameOffset:
    x, y, z = node["xyz"].vector(3)
    r, p, w = node["rpy"].vector(3)
    return FrameOffset(node["name"].text(), parent, (x, y, z), (r, p, w))


def _vec3(node: YamlNode) -> tuple[float, float, float]:
    x, y, z = node.vector(3)
    return x, y, z


def _groups(root: YamlNode, facts: RobotFacts) -> dict[str, tuple[str, ...]]:
    node = root["groups"]
    moving = {joint.name for joint in facts.moving_joints}
    owner: dict[str, str] = {}
    groups: dict[str, tuple[str, ...]] = {}
    for name, child in node.items():
        joints = child.names()
        for index, joint in enumerate(joints):
            if joint not in moving:
                raise RobotFileError(root.path, f"{child.field}[{index}]",
                                     f"'{joint}' is not a moving joint of the facts; "
                                     f"known: {', '.join(sorted(moving))}")
            if joint in owner:
                raise child.fail(f"'{joint}' is already in group '{owner[joint]}'")
            owner[joint] = name
        groups[name] = joints
    missing = sorted(moving - set(owner))
    if missing:
        raise node.fail(f"joints in no group: {', '.join(missing)}")
    return groups


def _home(root: YamlNode, facts: RobotFacts) -> dict[str, float]:
    node = root["home"]
    home: dict[str, float] = {}
    for joint in facts.moving_joints:
        value = node[joint.name].number()
        if not joint.lower <= value <= joint.upper:
            raise node[joint.name].fail(
                f"{value:g} is outside the joint's limits [{joint.lower:g}, {joint.upper:g}]")
        home[joint.name] = value
    extra = sorted(set(node.keys()) - set(home))
    if extra:
        raise node.fail(f"not moving joints of the facts: {', '.join(extra)}")
    return home


def _park(root: YamlNode, facts: RobotFacts, groups: dict[str, tuple[str, ...]]
          ) -> dict[str, float]:
    node = root["park"]
    arms = [joint for name, joints in groups.items() if name.endswith("_arm") for joint in joints]
    node.only(arms)
    limits = {joint.name: joint for joint in facts.moving_joints}
    park: dict[str, float] = {}
    for name in arms:
        value = node[name].number()
        joint = limits[name]
        if not joint.lower <= value <= joint.upper:
            raise node[name].fail(
                f"{value:g} is outside the joint's limits [{joint.lower:g}, {joint.upper:g}]")
        park[name] = value
    return park


def _torso_postures(root: YamlNode, facts: RobotFacts, groups: dict[str, tuple[str, ...]],
                    home: dict[str, float]) -> dict[str, tuple[float, ...]]:
    torso = groups.get("torso", ())
    postures: dict[str, tuple[float, ...]] = {"home": tuple(home[j] for j in torso)}
    if not root.has("torso_postures"):
        return postures
    limits = {joint.name: joint for joint in facts.moving_joints}
    for name, node in root["torso_postures"].items():
        values = node.vector(len(torso))
        for joint, value in zip(torso, values, strict=True):
            low, high = limits[joint].lower, limits[joint].upper
            if not low <= value <= high:
                raise node.fail(f"{joint} = {value:g} is outside the joint's limits "
                                f"[{low:g}, {high:g}]")
        if name == "home" and values != postures["home"]:
            raise node.fail(f"home must be home's torso {list(postures['home'])}")
        postures[name] = values
    return postures


def _grippers(root: YamlNode, facts: RobotFacts,
              groups: dict[str, tuple[str, ...]]) -> dict[str, GripperSpec]:
    mapping = root["gripper_mapping"]
    o0, o1 = mapping["opening"].vector(2)
    s0, s1 = mapping["stroke"].vector(2)
    if o0 != 0.0 or o1 <= o0:
        raise mapping["opening"].fail(f"expected [0, max opening > 0], got [{o0:g}, {o1:g}]")
    if s0 == s1:
        raise mapping["stroke"].fail("the closed and open strokes are equal")
    node = root["grippers"]
    grippers: dict[str, GripperSpec] = {}
    for side in ARM_SIDES:
        child = node[side]
        group = child["group"].text(tuple(groups))
        link = child["link"].text(facts.links)
        fingers = groups[group]
        if len(fingers) != 2:
            raise child["group"].fail(f"group '{group}' has {len(fingers)} joints, not 2 fingers")
        first, second = facts.joint(fingers[0]), facts.joint(fingers[1])
        for joint in (first, second):
            if joint.type != "prismatic" or joint.parent != link:
                raise child["group"].fail(f"'{joint.name}' is not a prismatic finger on '{link}'")
        if (first.lower, second.upper) != (0.0, 0.0) or first.upper - second.lower != o1:
            raise mapping["opening"].fail(
                f"the {side} fingers' limits [{first.lower:g}, {first.upper:g}] and "
                f"[{second.lower:g}, {second.upper:g}] give openings 0 .. "
                f"{first.upper - second.lower:g} m, not {o0:g} .. {o1:g}")
        grippers[side] = GripperSpec(side, group, link, (first.name, second.name),
                                     _offset(child["tcp"], link), (o0, o1), (s0, s1),
                                     _offset(child["fingertips"], link))
    return grippers


def _operating_limits(root: YamlNode, facts: RobotFacts,
                      groups: dict[str, tuple[str, ...]]) -> OperatingLimits:
    node = root["operating_limits"]
    scale = node["speed_scale"].positive()
    if scale > 1.0:
        raise node["speed_scale"].fail(f"expected a scale in (0, 1], got {scale:g}")
    margin = node["position_margin"].number()
    if margin < 0.0:
        raise node["position_margin"].fail(f"expected a margin >= 0, got {margin:g}")
    rates: dict[str, GroupRate] = {}
    rate_nodes = node["groups"]
    for group, joints in groups.items():
        rate = rate_nodes[group]
        velocity, acceleration = rate["velocity"].positive(), rate["acceleration"].positive()
        for joint in (facts.joint(name) for name in joints):
            if velocity > joint.velocity:
                raise rate["velocity"].fail(f"{velocity:g} exceeds the motor limit "
                                            f"{joint.velocity:g} of '{joint.name}'")
        rates[group] = GroupRate(velocity, acceleration)
    return OperatingLimits(scale, margin, rates)


def _collision_pairs(root: YamlNode, facts: RobotFacts) -> tuple[tuple[str, str], ...]:
    pairs: set[tuple[str, str]] = set()
    for entry in root["collision_pairs"].sequence():
        lists = []
        for key in ("a", "b"):
            links = entry[key].names()
            for index, link in enumerate(links):
                if link not in facts.links:
                    raise RobotFileError(root.path, f"{entry[key].field}[{index}]",
                                         f"'{link}' is not a link of the facts")
            lists.append(links)
        for a in lists[0]:
            for b in lists[1]:
                if a == b:
                    raise entry.fail(f"'{a}' is paired with itself")
                pairs.add((a, b) if a < b else (b, a))
    return tuple(sorted(pairs))


def _cameras(root: YamlNode, facts: RobotFacts) -> tuple[CameraSpec, ...]:
    cameras: list[CameraSpec] = []
    for node in root["cameras"].sequence():
        name = node["name"].text()
        if any(camera.name == name for camera in cameras):
            raise node["name"].fail(f"camera '{name}' is defined twice")
        kind = node["kind"].text(("rgb", "rgbd"))
        mount = node["mount"].text(facts.links)
        depth: tuple[float, float] | None = None
        if kind == "rgbd":
            near, far = node["depth_range"].vector(2)
            if not 0.0 < near < far:
                raise node["depth_range"].fail(f"expected 0 < near < far, got [{near:g}, {far:g}]")
            depth = (near, far)
        fovy = node["fovy_deg"].positive()
        if fovy >= 180.0:
            raise node["fovy_deg"].fail(f"expected a field of view under 180 deg, got {fovy:g}")
        cameras.append(CameraSpec(
            name=name, kind="rgbd" if kind == "rgbd" else "rgb", mount=mount,
            optical=_offset(node["optical"], mount), width=node["width"].positive_integer(),
            height=node["height"].positive_integer(), fovy_deg=fovy, housing=_vec3(node["housing"]),
            depth_range=depth))
    return tuple(cameras)


def _link_names(node: YamlNode, facts: RobotFacts) -> tuple[str, ...]:
    """A geometry key: a link of the facts, or an arm/gripper link name without its side."""
    key = node.field.rsplit(".", 1)[-1]
    if key in facts.links:
        return (key,)
    sided = tuple(f"{side}_{key}" for side in ARM_SIDES)
    if all(name in facts.links for name in sided):
        return sided
    raise node.fail(f"'{key}' names no link (with or without a side prefix)")


def _geometry(root: YamlNode, facts: RobotFacts) -> GeometrySpec:
    node = root["geometry"]
    bones: dict[str, float] = {}
    for _key, child in node["bones"].items():
        for link in _link_names(child, facts):
            if len(facts.children(link)) != 1:
                raise child.fail(f"'{link}' has {len(facts.children(link))} child joints; "
                                 "a bone needs exactly one (give it boxes instead)")
            bones[link] = child.positive()
    boxes: dict[str, tuple[BoxSpec, ...]] = {}
    for _key, child in node["boxes"].items():
        shapes = tuple(BoxSpec(_vec3(item["center"]), _vec3(item["half"]))
                       for item in child.sequence())
        for link in _link_names(child, facts):
            boxes[link] = shapes
    pad = node["finger_pad"]
    start, end = pad["start"].number(), pad["end"].number()
    if end <= start:
        raise pad["end"].fail(f"the pad ends ({end:g}) before it starts ({start:g})")
    friction = pad["friction"].positive()
    if friction > 1.5:
        raise pad["friction"].fail(f"{friction:g} is above 1.5, more than rubber on plastic")
    return GeometrySpec(bones, boxes, node["wheel"]["width"].positive(),
                        FingerPadSpec(start, end, pad["thickness"].positive(),
                                      pad["height"].positive(), friction))


def _gains(node: YamlNode) -> JointGains:
    values = {}
    for key in ("armature", "damping"):
        value = node[key].number()
        if value < 0.0:
            raise node[key].fail(f"expected a number >= 0, got {value:g}")
        values[key] = value
    return JointGains(node["kp"].positive(), node["kv"].positive(), values["armature"],
                      values["damping"])


def _control(root: YamlNode, facts: RobotFacts,
             grippers: dict[str, GripperSpec]) -> ControlSpec:
    node = root["control"]
    timestep, rate = node["timestep"].positive(), node["rate"].positive()
    steps = 1.0 / (rate * timestep)
    if steps < 1.0 - 1e-9 or abs(steps - round(steps)) > 1e-6:
        raise node["rate"].fail(f"a control period of 1/{rate:g} s is not a whole number of "
                                f"{timestep:g} s physics steps")
    fingers = {finger for gripper in grippers.values() for finger in gripper.fingers}
    servoed = [joint for joint in facts.moving_joints if joint.name not in fingers]
    known = {joint.name for joint in servoed}
    joints: dict[str, JointGains] = {}
    for key, child in node["joints"].items():
        names = (key,) if key in known else tuple(f"{side}_{key}" for side in ARM_SIDES)
        if not all(name in known for name in names):
            raise child.fail(f"'{key}' names no arm or torso joint (with or without a side "
                             f"prefix); known: {', '.join(sorted(known))}")
        for name in names:
            joints[name] = _gains(child)
    missing = [joint.name for joint in servoed if joint.name not in joints]
    if missing:
        raise node["joints"].fail(f"no gains for: {', '.join(missing)}")
    drive = node["fingers"]
    force = drive["force"].positive()
    for finger in sorted(fingers):
        effort = facts.joint(finger).effort
        if force > effort:
            raise drive["force"].fail(f"{force:g} N exceeds the motor limit {effort:g} N of "
                                      f"'{finger}'")
    return ControlSpec(timestep, rate, {j.name: joints[j.name] for j in servoed},
                       FingerDrive(_gains(drive), force))


def _check_frame_names(root: YamlNode, facts: RobotFacts, grippers: dict[str, GripperSpec],
                       cameras: tuple[CameraSpec, ...]) -> None:
    taken = set(facts.links) | {joint.name for joint in facts.joints}
    named = [(f"grippers.{side}.{kind}.name", frame) for side, g in grippers.items()
             for kind, frame in zip(("tcp", "fingertips"), g.contact_frames, strict=True)]
    named += [(f"cameras[{i}].optical.name", c.optical) for i, c in enumerate(cameras)]
    for field, frame in named:
        if frame.name in taken:
            raise RobotFileError(root.path, field,
                                 f"'{frame.name}' is already a link, joint or frame name")
        taken.add(frame.name)


def _check_fingertips(root: YamlNode, grippers: dict[str, GripperSpec],
                      pad: FingerPadSpec) -> None:
    """The fingertips frame sits where the pads end: the tool-centre point (the pads'
    middle) moved on along the approach axis by the pad's half length, same rotation."""
    for side, gripper in grippers.items():
        tcp, tips = gripper.tcp, gripper.fingertips
        want = (tcp.xyz[0] + pad.end - pad.middle, tcp.xyz[1], tcp.xyz[2])
        off = any(abs(a - b) > 1e-6 for a, b in zip(tips.xyz, want, strict=True))
        if off or tips.rpy != tcp.rpy:
            node = root["grippers"][side]["fingertips"]
            raise node.fail(
                f"the fingertips must lie where the pads end: xyz "
                f"[{want[0]:g}, {want[1]:g}, {want[2]:g}] and the tcp's rpy "
                f"[{', '.join(f'{v:g}' for v in tcp.rpy)}] (geometry.finger_pad: start "
                f"{pad.start:g}, end {pad.end:g}), not xyz "
                f"[{', '.join(f'{v:g}' for v in tips.xyz)}]")


def _tcp_box(workspace: YamlNode
             ) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    if not workspace.has("tcp_box"):
        return Workspace.tcp_box
    box = workspace["tcp_box"]
    lower, upper = box["lower"].vector(3), box["upper"].vector(3)
    if not all(low < high for low, high in zip(lower, upper, strict=True)):
        raise box.fail(f"lower {list(lower)} must be below upper {list(upper)} on every axis")
    return (lower[0], lower[1], lower[2]), (upper[0], upper[1], upper[2])


def load_robot_spec(robot_dir: Path | None = None) -> RobotSpec:
    """Reads `robot_dir/robot.yaml` (default: the shipped R1-Lite) and the facts it names.

    Raises:
        RobotFileError: a file is missing, or a field is missing, malformed or disagrees
            with the facts (the message names the file and the field).
    """
    folder = default_robot_dir() if robot_dir is None else robot_dir
    root = YamlNode.load(folder / ROBOT_FILE)
    facts = load_facts(folder / root["facts"].text())
    if root["robot"].text() != facts.robot:
        raise root["robot"].fail(f"the facts describe '{facts.robot}'")
    groups = _groups(root, facts)
    grippers = _grippers(root, facts, groups)
    cameras = _cameras(root, facts)
    _check_frame_names(root, facts, grippers, cameras)
    geometry = _geometry(root, facts)
    _check_fingertips(root, grippers, geometry.finger_pad)
    workspace = root["workspace"]
    home = _home(root, facts)
    return RobotSpec(
        path=folder / ROBOT_FILE,
        robot=facts.robot,
        facts=facts,
        urdf_path=folder / root["urdf"].text(),
        mjcf_path=folder / root["mjcf"].text(),
        groups=groups,
        home=home,
        park=_park(root, facts, groups),
        torso_postures=_torso_postures(root, facts, groups, home),
        workspace=Workspace(workspace["table_height"].positive(),
                            workspace["above_table"].positive(),
                            workspace["in_front"].positive(),
                            workspace["lateral"].positive(),
                            _tcp_box(workspace)),
        grippers=grippers,
        operating_limits=_operating_limits(root, facts, groups),
        collision_pairs=_collision_pairs(root, facts),
        cameras=cameras,
        geometry=geometry,
        control=_control(root, facts, grippers),
    )
