"""Writes a `RobotDescription` as URDF (read by Pinocchio).

URDF has no capsule, so a capsule is written as its cylinder and two end spheres (the
same solid). Fixed frames (tool-centre points, camera optical frames) become massless
links on fixed joints named `<frame>_joint`.
"""

from xml.sax.saxutils import quoteattr

from maniskill.robot.description import Inertial, Link, RobotDescription, Shape
from maniskill.robot.facts import JointFact
from maniskill.robot.rotations import matrix_to_rpy


def number(value: float) -> str:
    """`value` rounded to 1e-12 and written with 12 significant digits, no negative zero
    (so rounding noise cannot make the generated files differ between machines)."""
    text = format(round(float(value), 12), ".12g")
    return "0" if text in ("-0", "0") else text


def numbers(values: tuple[float, ...] | list[float]) -> str:
    """Space-separated `number`s."""
    return " ".join(number(v) for v in values)


def _origin(xyz: tuple[float, ...], rpy: tuple[float, ...]) -> str:
    return f'<origin xyz="{numbers(xyz)}" rpy="{numbers(rpy)}"/>'


def _geometries(shape: Shape) -> list[tuple[str, str]]:
    """(origin, geometry) elements of one shape."""
    rpy = matrix_to_rpy(shape.axes)
    centre = tuple(shape.centre)
    if shape.kind == "box":
        size = numbers([2.0 * h for h in shape.size])
        return [(_origin(centre, rpy), f'<box size="{size}"/>')]
    radius, length = shape.size[0], shape.length
    parts = [(_origin(centre, rpy),
              f'<cylinder radius="{number(radius)}" length="{number(length)}"/>')]
    if shape.kind == "capsule":
        for end in (shape.start, shape.end):
            parts.append((_origin(end, (0.0, 0.0, 0.0)), f'<sphere radius="{number(radius)}"/>'))
    return parts


def _inertial(inertial: Inertial) -> list[str]:
    i = inertial.inertia
    return [
        "    <inertial>",
        f"      {_origin(inertial.com, (0.0, 0.0, 0.0))}",
        f'      <mass value="{number(inertial.mass)}"/>',
        f'      <inertia ixx="{number(i[0][0])}" ixy="{number(i[0][1])}" ixz="{number(i[0][2])}"'
        f' iyy="{number(i[1][1])}" iyz="{number(i[1][2])}" izz="{number(i[2][2])}"/>',
        "    </inertial>",
    ]


def _link(link: Link) -> list[str]:
    if not link.shapes and link.inertial is None:
        return [f"  <link name={quoteattr(link.name)}/>"]
    lines = [f"  <link name={quoteattr(link.name)}>"]
    if link.inertial is not None:
        lines += _inertial(link.inertial)
    for shape in link.shapes:
        rgba = numbers(shape.rgba)
        for origin, geometry in _geometries(shape):
            lines += [
                f"    <visual name={quoteattr(shape.name)}>",
                f"      {origin}",
                f"      <geometry>{geometry}</geometry>",
                f'      <material name={quoteattr(shape.name)}><color rgba="{rgba}"/></material>',
                "    </visual>",
                f"    <collision name={quoteattr(shape.name)}>",
                f"      {origin}",
                f"      <geometry>{geometry}</geometry>",
                "    </collision>",
            ]
    lines.append("  </link>")
    return lines


def _joint(joint: JointFact) -> list[str]:
    lines = [
        f"  <joint name={quoteattr(joint.name)} type={quoteattr(joint.type)}>",
        f"    {_origin(joint.xyz, joint.rpy)}",
        f"    <parent link={quoteattr(joint.parent)}/>",
        f"    <child link={quoteattr(joint.child)}/>",
    ]
    if joint.moves:
        lines += [
            f'    <axis xyz="{numbers(joint.axis)}"/>',
            f'    <limit lower="{number(joint.lower)}" upper="{number(joint.upper)}"'
            f' effort="{number(joint.effort)}" velocity="{number(joint.velocity)}"/>',
        ]
    lines.append("  </joint>")
    return lines


def write_urdf(description: RobotDescription, header: str) -> str:
    """The URDF text of `description`; `header` is put in a leading XML comment."""
    lines = ['<?xml version="1.0"?>', f"<!-- {header} -->",
             f"<robot name={quoteattr(description.robot)}>"]
    for link in description.links:
        lines += _link(link)
    for joint in description.joints:
        lines += _joint(joint)
    for frame in description.frames:
        lines += [f"  <link name={quoteattr(frame.name)}/>"]
        lines += _joint(JointFact(f"{frame.name}_joint", "fixed", frame.parent, frame.name,
                                  frame.xyz, frame.rpy))
    lines.append("</robot>")
    return "\n".join(lines) + "\n"

