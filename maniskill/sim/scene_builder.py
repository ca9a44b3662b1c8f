"""The MuJoCo world of a scene: the robot's MJCF, a table, a floor, lights and the objects.

`build_scene(spec, seed)` lays the objects out (`scene_layout.lay_out`), writes one MJCF
document that includes `robots/r1lite/r1lite.xml` and compiles it, at the robot's `home`
keyframe (joint targets included, so the arms hold still). Every object is one instance:
its bodies (and a cloth's vertex bodies) map to an instance id 1..n in scene order, the
table to 0, so a segmentation image can be read per object.
"""

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import mujoco  # type: ignore[import-not-found, import-untyped, unused-ignore]
import numpy as np

from maniskill.robot import load_robot_spec
from maniskill.sim.objects.fixture_mjcf import (
    bead_elements,
    bead_geom,
    mounted_element,
    mounted_exclude,
)
from maniskill.sim.objects.fixture_spec import BeadsSpec
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.objects.object_mjcf import geom_names, object_element
from maniskill.sim.reach_map import ReachMap
from maniskill.sim.scene_errors import SceneFileError
from maniskill.sim.scene_layout import Layout, TableSpec, lay_out
from maniskill.sim.scene_spec import SceneSpec

#: Objects start this far [m] above the table, then drop onto it (fixtures mounted on the
#: table start on it).
DROP = 0.002
_TABLE_THICKNESS = 0.03
#: The table's body in every scene.
TABLE_BODY = "table"
_LEG = 0.025
TABLE_RGBA = (0.72, 0.58, 0.42, 1.0)


@dataclass(frozen=True)
class SceneInstance:
    """One object of a built scene: instance `index` (1..n), scene `id`, library `object`,
    its `group`, the `bodies` that belong to it and its rigid `geoms` by name."""

    index: int
    id: str
    object: str
    group: str
    bodies: tuple[str, ...]
    geoms: tuple[str, ...]


@dataclass(frozen=True)
class BuiltScene:
    """A compiled scene: its spec, layout, MJCF text, instances, model and state."""

    spec: SceneSpec
    layout: Layout
    xml: str
    instances: tuple[SceneInstance, ...]
    model: mujoco.MjModel
    data: mujoco.MjData

    def instance(self, ident: str) -> SceneInstance:
        """The instance with scene id `ident`.

        Raises:
            KeyError: no such object in the scene.
        """
        for instance in self.instances:
            if instance.id == ident:
                return instance
        raise KeyError(ident)

    def body_instances(self) -> np.ndarray:
        """For every body id, its instance index (0: robot, table, world)."""
        table = np.zeros(self.model.nbody, dtype=int)
        for instance in self.instances:
            for name in instance.bodies:
                table[self.model.body(name).id] = instance.index
        return table

    def geom_instances(self) -> np.ndarray:
        """For every geom id, the instance index of its body (0: robot, table, floor)."""
        result: np.ndarray = self.body_instances()[self.model.geom_bodyid]
        return result

    def settle(self, seconds: float) -> None:
        """Steps the simulation `seconds` [s] with the robot holding its targets."""
        steps = round(seconds / self.model.opt.timestep)
        mujoco.mj_step(self.model, self.data, nstep=max(steps, 1))


def _table(world: ET.Element, table: TableSpec) -> None:
    body = ET.SubElement(world, "body", name=TABLE_BODY)
    cx, hx = (table.near + table.far) / 2, (table.far - table.near) / 2
    top_z = table.height - _TABLE_THICKNESS / 2
    common: dict[str, str] = {"contype": "1", "conaffinity": "1", "condim": "3",
              "friction": "0.8 0.005 0.0001"}
    rgba = " ".join(f"{v:g}" for v in TABLE_RGBA)
    ET.SubElement(body, "geom", {"name": "table/top", "type": "box", "pos": f"{cx:g} 0 {top_z:g}",
                                 "size": f"{hx:g} {table.half_width:g} "
                                         f"{_TABLE_THICKNESS / 2:g}",
                                 "rgba": rgba, **common})
    leg_h = (table.height - _TABLE_THICKNESS) / 2
    for k, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        pos = f"{cx + sx * (hx - _LEG):g} {sy * (table.half_width - _LEG):g} {leg_h:g}"
        ET.SubElement(body, "geom", {"name": f"table/leg/{k}", "type": "box", "pos": pos,
                                     "size": f"{_LEG:g} {_LEG:g} {leg_h:g}",
                                     "rgba": "0.45 0.35 0.25 1", **common})


def scene_xml(spec: SceneSpec, layout: Layout, library: ObjectLibrary,
              robot_mjcf: Path) -> str:
    """The MJCF document of `spec` laid out as `layout`, including `robot_mjcf`."""
    root = ET.Element("mujoco", model=f"scene_{spec.name}")
    ET.SubElement(root, "include", file=str(robot_mjcf))
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "headlight", ambient="0.35 0.35 0.35", diffuse="0.5 0.5 0.5",
                  specular="0.1 0.1 0.1")
    ET.SubElement(visual, "quality", shadowsize="2048")
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "geom", name="floor", type="plane", size="3 3 0.05",
                  rgba="0.82 0.82 0.8 1", contype="1", conaffinity="1")
    ET.SubElement(world, "light", name="key", pos="1.6 0.6 2.6", dir="-0.55 -0.2 -0.8",
                  directional="true", diffuse="0.5 0.5 0.5", castshadow="true")
    _table(world, layout.table)
    excludes = []
    for pose in layout.poses:
        obj = library.get(pose.object)
        low, _ = obj.bounds()
        z = layout.table.height - float(low[2]) + (0.0 if obj.body == "mounted" else DROP)
        at = (pose.x, pose.y, z)
        if obj.body == "mounted":
            world.append(mounted_element(obj, pose.id, at, pose.yaw))
            excludes.append(mounted_exclude(obj, pose.id))
        else:
            world.append(object_element(obj, pose.id, at, pose.yaw))
        if isinstance(obj.fixture, BeadsSpec):
            world.extend(bead_elements(obj, pose.id, at, pose.yaw))
    if excludes:
        ET.SubElement(root, "contact").extend(excludes)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode")


def _instances(spec: SceneSpec, library: ObjectLibrary,
               model: mujoco.MjModel) -> tuple[SceneInstance, ...]:
    names = [model.body(i).name for i in range(model.nbody)]
    result = []
    for index, placement in enumerate(spec.objects, start=1):
        obj = library.get(placement.object)
        ident = placement.id
        if obj.body == "cloth":
            bodies = tuple(n for n in names if n.startswith(f"{ident}_"))
            geoms: tuple[str, ...] = ()
        else:
            bodies = tuple(n for n in names if n == ident or n.startswith(f"{ident}/"))
            geoms = tuple(geom_names(ident, obj.primitives))
            if isinstance(obj.fixture, BeadsSpec):
                geoms += tuple(bead_geom(ident, k) for k in range(obj.fixture.count))
        result.append(SceneInstance(index, ident, obj.name, obj.group, bodies, geoms))
    return tuple(result)


def build_scene(spec: SceneSpec, seed: int = 0, library: ObjectLibrary | None = None,
                reach: ReachMap | None = None, robot_dir: Path | None = None) -> BuiltScene:
    """Lays `spec` out for `seed` and compiles its world at the robot's home keyframe.

    Raises:
        SceneFileError: a fixed placement is invalid (see `lay_out`), or MuJoCo rejects the
            world (its message kept).
        LayoutError: no free layout was found.
        RobotFileError: the robot's files are missing or malformed.
    """
    library = load_object_library() if library is None else library
    layout = lay_out(spec, seed, library, reach,
                     table=TableSpec(height=load_robot_spec(robot_dir).workspace.table_height))
    xml = scene_xml(spec, layout, library, load_robot_spec(robot_dir).mjcf_path)
    try:
        model = mujoco.MjModel.from_xml_string(xml)
    except ValueError as error:
        raise SceneFileError(spec.path, "", f"MuJoCo cannot build the world: {error}") from None
    data = mujoco.MjData(model)
    keys = [model.key(i).name for i in range(model.nkey)]
    if "home" in keys:
        mujoco.mj_resetDataKeyframe(model, data, keys.index("home"))
    mujoco.mj_forward(model, data)
    return BuiltScene(spec, layout, xml, _instances(spec, library, model), model, data)
