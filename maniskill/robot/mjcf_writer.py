"""Writes a `RobotDescription` as MJCF (read by MuJoCo).

Every URDF link is a body of the same name (base_link welded to the world, so MuJoCo's
world frame is base_link); tool-centre points and optical frames are sites of the same
name as in the URDF; each camera is a `<camera>` named as in robot.yaml, oriented by
`flip_optical_mujoco` (MuJoCo cameras look along -z). Robot geoms have contype 2 and
conaffinity 1: they touch the world's ordinary geoms (contype 1) but not each other,
self-collision being checked kinematically from robot.yaml's pairs. Finger pads use
condim 4 (torsional friction) with elliptic cones and impratio 10 (set in `<option>`).
Sites are in group 4, which MuJoCo does not draw by default (camera images show no
markers). The keyframe "home" holds robot.yaml's home configuration (qpos in tree order, which is
the order of the joints in the file).
"""

from xml.sax.saxutils import quoteattr

import numpy as np

from maniskill.robot.camera_convention import flip_optical_mujoco
from maniskill.robot.description import Link, RobotDescription, Shape
from maniskill.robot.rotations import matrix_to_quaternion, rpy_to_matrix
from maniskill.robot.urdf_writer import number, numbers

_JOINT_TYPES = {"revolute": "hinge", "prismatic": "slide"}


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


def _bodies(parent: str, description: RobotDescription, depth: int) -> list[str]:
    lines = []
    indent = "  " * depth
    for joint in description.joints:
        if joint.parent != parent:
            continue
        link = description.link(joint.child)
        lines.append(f"{indent}<body name={quoteattr(link.name)} pos=\"{numbers(joint.xyz)}\""
                     f"{_quat(rpy_to_matrix(joint.rpy))}>")
        if joint.moves:
            effort = number(joint.effort)
            lines.append(
                f'{indent}  <joint name={quoteattr(joint.name)} type="{_JOINT_TYPES[joint.type]}"'
                f' axis="{numbers(joint.axis)}" range="{number(joint.lower)} {number(joint.upper)}"'
                f' actuatorfrcrange="-{effort} {effort}"/>')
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
    lines = [
        f"<!-- {header} -->",
        f"<mujoco model={quoteattr(description.robot)}>",
        '  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>',
        '  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>',
        f'  <visual><global offwidth="{width}" offheight="{height}"/></visual>',
        "  <default>",
        '    <geom contype="2" conaffinity="1" condim="3" friction="0.8 0.005 0.0001"/>',
        "    <default class=\"pad\">",
        f'      <geom condim="4" friction="{friction} 0.01 0.0001" solref="0.01 1"'
        ' solimp="0.95 0.99 0.001"/>',
        "    </default>",
        "  </default>",
        "  <worldbody>",
        f"    <body name={quoteattr(base.name)}>",
        *_body_contents(base, description, "      "),
        *_bodies(base.name, description, 3),
        "    </body>",
        "  </worldbody>",
        "  <keyframe>",
        f'    <key name="home" qpos="{numbers(home)}"/>',
        "  </keyframe>",
        "</mujoco>",
    ]
    return "\n".join(lines) + "\n"
