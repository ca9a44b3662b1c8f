"""Writes a `RobotDescription` as MJCF (read by MuJoCo).

Every URDF link is a body of the same name (base_link welded to the world, so MuJoCo's
world frame is base_link); tool-centre points and optical frames are sites of the same
name as in the URDF; each camera is a `<camera>` named as in robot.yaml, oriented by
`flip_optical_mujoco` (MuJoCo cameras look along -z). Robot geoms have contype 2 and
conaffinity 1: they touch the world's ordinary geoms (contype 1) but not each other,
self-collision being checked kinematically from robot.yaml's pairs. Finger pads use
condim 4 (torsional friction) with elliptic cones and impratio 10 (set in `<option>`), and
a contact time constant of their own (priority over the object's): MuJoCo's contact
stiffness scales with the mass it acts on, so at 10 ms the 20 N squeeze went 5.8 mm into a
7 g pencil and through it.
Sites are in group 4, which MuJoCo does not draw by default (camera images show no
markers).

Control (robot.yaml `control`): every arm and torso joint has a `<position>` actuator
`<joint>_pos` (stiffness kp, ctrl = target position) and a `<velocity>` actuator `<joint>_vel`
(gain kv, ctrl = target velocity, the feed-forward); their sum, with gravity compensation
(`gravcomp="1"` on every body with mass, routed through the actuators by
`actuatorgravcomp`), is clamped to the joint's `actuatorfrcrange`, the facts' effort. Each
finger has one `<position>` actuator `<finger>_pos` (kp, kv) whose force is capped at the
drive's force, its setpoint range reaching the drive's squeeze past closed (a close aims
there, so a thin object is squeezed with the full force too); an equality keeps each
gripper's fingers symmetric (finger 2 = -finger 1, the gripper's mechanism). Joints carry
robot.yaml's armature and damping. The physics timestep is robot.yaml's. The keyframe
"home" holds robot.yaml's home configuration (qpos in tree order, the order of the joints
in the file) with the actuators' setpoints at it.
"""

from xml.sax.saxutils import quoteattr

import numpy as np

from maniskill.robot.camera_convention import flip_optical_mujoco
from maniskill.robot.control_spec import JointGains
from maniskill.robot.description import Link, RobotDescription, Shape
from maniskill.robot.facts import JointFact
from maniskill.robot.rotations import matrix_to_quaternion, rpy_to_matrix
from maniskill.robot.urdf_writer import number, numbers

_JOINT_TYPES = {"revolute": "hinge", "prismatic": "slide"}

#: The pads' contact time constant [s]: twice the 2 ms physics step, the stiffest MuJoCo
#: keeps stable.
PAD_TIMECONST = 0.004


def _quat(rotation: np.typing.NDArray[np.float64]) -> str:
    """` quat="…"` for a rotation, or "" for the identity."""
    q = matrix_to_quaternion(rotation)
    if abs(q[0] - 1.0) < 1e-15:
        return ""
    return f' quat="{numbers(q)}"'


def _geom(shape: Shape) -> str:
    name = quoteattr(shape.name)
    cls = ' class="pad"' if shape.surface == "pad" else ""
    rgba = numbers(shape.rgba)
    if shape.kind == "box":
        return (f'<geom name={name}{cls} type="box" pos="{numbers(shape.start)}"'
                f'{_quat(shape.axes)} size="{numbers(shape.size)}" rgba="{rgba}"/>')
    return (f'<geom name={name}{cls} type="{shape.kind}" '
            f'fromto="{numbers((*shape.start, *shape.end))}" size="{number(shape.size[0])}"'
            f' rgba="{rgba}"/>')


def _body_contents(link: Link, description: RobotDescription, indent: str) -> list[str]:
    lines = []
    if link.inertial is not None:
        i = link.inertial.inertia
        full = (i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2])
        lines.append(f'{indent}<inertial pos="{numbers(link.inertial.com)}" '
                     f'mass="{number(link.inertial.mass)}" fullinertia="{numbers(full)}"/>')
    lines += [indent + _geom(shape) for shape in link.shapes]
    for frame in description.frames:
        if frame.parent == link.name:
            lines.append(f'{indent}<site name={quoteattr(frame.name)} pos="{numbers(frame.xyz)}"'
                         f'{_quat(frame.rotation)} size="0.005" group="4"/>')
    for camera in description.cameras:
        if camera.optical.parent == link.name:
            lines.append(
                f'{indent}<camera name={quoteattr(camera.name)} pos="{numbers(camera.optical.xyz)}"'
                f'{_quat(flip_optical_mujoco(camera.optical.rotation))}'
                f' fovy="{number(camera.fovy_deg)}"/>')
    return lines


def _gains(joint: JointFact, description: RobotDescription) -> JointGains:
    control = description.control
    return control.joints.get(joint.name, control.fingers.gains)


def _joint(joint: JointFact, description: RobotDescription) -> str:
    gains, effort = _gains(joint, description), number(joint.effort)
    return (f'<joint name={quoteattr(joint.name)} type="{_JOINT_TYPES[joint.type]}"'
            f' axis="{numbers(joint.axis)}" range="{number(joint.lower)} {number(joint.upper)}"'
            f' actuatorfrcrange="-{effort} {effort}" actuatorgravcomp="true"'
            f' armature="{number(gains.armature)}" damping="{number(gains.damping)}"/>')


def _actuators(description: RobotDescription, indent: str) -> tuple[list[str], list[float]]:
    """The actuator lines and their setpoints at home (ctrl, in actuator order)."""
    lines, home = [], []
    control = description.control
    for joint in (j for j in description.joints if j.moves):
        name, gains = joint.name, _gains(joint, description)
        span = f'ctrlrange="{number(joint.lower)} {number(joint.upper)}"'
        if name in control.joints:
            lines.append(f'{indent}<position name={quoteattr(name + "_pos")} joint='
                         f'{quoteattr(name)} kp="{number(gains.kp)}" {span}/>')
            lines.append(f'{indent}<velocity name={quoteattr(name + "_vel")} joint='
                         f'{quoteattr(name)} kv="{number(gains.kv)}" ctrlrange='
                         f'"-{number(joint.velocity)} {number(joint.velocity)}"/>')
            home += [description.home[name], 0.0]
        else:
            force = number(control.fingers.force)
            # Past closed (the end of the joint's range nearest 0) by the squeeze.
            squeeze = control.fingers.squeeze_m
            lower, upper = joint.lower, joint.upper
            if abs(lower) <= abs(upper):
                lower -= squeeze
            else:
                upper += squeeze
            span = f'ctrlrange="{number(lower)} {number(upper)}"'
            lines.append(f'{indent}<position name={quoteattr(name + "_pos")} joint='
                         f'{quoteattr(name)} kp="{number(gains.kp)}" kv="{number(gains.kv)}"'
                         f' {span} forcerange="-{force} {force}"/>')
            home.append(description.home[name])
    return lines, home


def _couplings(description: RobotDescription, indent: str) -> list[str]:
    return [f'{indent}<joint name={quoteattr(group + "_coupling")} joint1={quoteattr(first)}'
            f' joint2={quoteattr(second)} polycoef="0 -1 0 0 0"/>'
            for group, (first, second) in description.grippers.items()]


def _bodies(parent: str, description: RobotDescription, depth: int) -> list[str]:
    lines = []
    indent = "  " * depth
    for joint in description.joints:
        if joint.parent != parent:
            continue
        link = description.link(joint.child)
        gravcomp = ' gravcomp="1"' if link.inertial is not None else ""
        lines.append(f"{indent}<body name={quoteattr(link.name)} pos=\"{numbers(joint.xyz)}\""
                     f"{_quat(rpy_to_matrix(joint.rpy))}{gravcomp}>")
        if joint.moves:
            lines.append(f"{indent}  {_joint(joint, description)}")
        lines += _body_contents(link, description, indent + "  ")
        lines += _bodies(link.name, description, depth + 1)
        lines.append(f"{indent}</body>")
    return lines


def write_mjcf(description: RobotDescription, header: str) -> str:
    """The MJCF text of `description`; `header` is put in a leading XML comment."""
    width, height = description.max_image
    base = description.link(description.base_link)
    friction = number(description.pad_friction)
    home = [description.home[joint.name] for joint in description.joints if joint.moves]
    actuators, setpoints = _actuators(description, "    ")
    lines = [
        f"<!-- {header} -->",
        f"<mujoco model={quoteattr(description.robot)}>",
        '  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>',
        f'  <option timestep="{number(description.control.timestep)}" integrator="implicitfast"'
        ' cone="elliptic" impratio="10"/>',
        f'  <visual><global offwidth="{width}" offheight="{height}"/></visual>',
        "  <default>",
        '    <geom contype="2" conaffinity="1" condim="3" friction="0.8 0.005 0.0001"/>',
        "    <default class=\"pad\">",
        f'      <geom condim="4" friction="{friction} 0.01 0.0001" priority="1"'
        f' solref="{number(PAD_TIMECONST)} 1" solimp="0.95 0.99 0.001"/>',
        "    </default>",
        "  </default>",
        "  <worldbody>",
        f"    <body name={quoteattr(base.name)}>",
        *_body_contents(base, description, "      "),
        *_bodies(base.name, description, 3),
        "    </body>",
        "  </worldbody>",
        "  <actuator>",
        *actuators,
        "  </actuator>",
        "  <equality>",
        *_couplings(description, "    "),
        "  </equality>",
        "  <keyframe>",
        f'    <key name="home" qpos="{numbers(home)}" ctrl="{numbers(setpoints)}"/>',
        "  </keyframe>",
        "</mujoco>",
    ]
    return "\n".join(lines) + "\n"
