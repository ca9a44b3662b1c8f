"""The scene's obstacles for the collision check.

Obstacles are upright boxes in base_link: one per object of the step (its points' box,
turned about z to their footprint's minimum-area rectangle, a disc's the upright cylinder
around it, grown by `inflation`), the table a slab whose top is the step's `table_height`.
What stands in the held object (`contents_of`: the bricks in a cup) is carried with it.
"""

import weakref

import numpy as np

from maniskill.compile.grounded_step import GroundedStep, ObjectGeometry
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.robot.scene_geometry import ObstacleBox

TABLE = "table"
#: An object stands in another (a brick in a cup) when its centre lies within this share of
#: the other's reach from its own centre in plan, and its lowest point at least
#: `CONTENTS_FLOOR_M` [m] over the other's lowest (on its floor, not beside it on the table).
CONTENTS_REACH = 0.9
CONTENTS_FLOOR_M = 0.002


def scene_obstacles(
    step: GroundedStep, options: SceneCheckOptions | None = None
) -> tuple[ObstacleBox, ...]:
    """The table slab and one box per object of `step` other than its held object (the
    obstacles, then the target), in base_link."""
    opts = options or SceneCheckOptions()
    low, high = opts.table_x
    table = ObstacleBox(
        TABLE,
        np.array([(low + high) / 2.0, 0.0, step.table_height - opts.table_thickness / 2.0]),
        np.array([(high - low) / 2.0, opts.table_half_width, opts.table_thickness / 2.0]),
    )
    objects = [*step.obstacles]
    if step.target is not None and (step.held is None or step.target.name != step.held.name):
        objects.append(step.target)
    boxes = [object_box(o, opts.inflation) for o in objects]
    return (table, *boxes)


#: The boxes already fitted to each grounded object, by inflation: a footprint's hull costs
#: about 2 ms on a 3000-point cloud and every arm, twin and replan checks the same objects.
_BOXES: "weakref.WeakKeyDictionary[ObjectGeometry, dict[float, ObstacleBox]]" = (
    weakref.WeakKeyDictionary())


def object_box(geometry: ObjectGeometry, inflation: float) -> ObstacleBox:
    """The upright box (a disc's cylinder) of a grounded object's points, grown by
    `inflation` [m] (`ObstacleBox.upright_around`), fitted once per object."""
    fitted = _BOXES.setdefault(geometry, {})
    if inflation not in fitted:
        fitted[inflation] = ObstacleBox.upright_around(geometry.name, geometry.points,
                                                       inflation)
    return fitted[inflation]


def contents_of(holder: ObjectGeometry, others: tuple[ObjectGeometry, ...]
                ) -> tuple[ObjectGeometry, ...]:
    """Those of `others` that stand in `holder` (see `CONTENTS_REACH`): what moves with it
    when it is carried (the bricks in the cup that is poured)."""
    centre = holder.points[:, :2].mean(axis=0)
    reach = float(np.linalg.norm(holder.points[:, :2] - centre, axis=1).max())
    floor = float(holder.points[:, 2].min()) + CONTENTS_FLOOR_M
    return tuple(o for o in others
                 if float(np.linalg.norm(o.points[:, :2].mean(axis=0) - centre))
                 <= CONTENTS_REACH * reach and float(o.points[:, 2].min()) >= floor)
