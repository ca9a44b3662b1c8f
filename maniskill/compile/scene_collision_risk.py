"""A scene collision as the `CollisionRisk` it raises, and when along the step's timed
trajectory it happens (worked out only when asked: timing costs more than the check).
"""

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.collision_risk import CollisionRisk
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.joint_path import JointPath
from maniskill.compile.scene_check_records import SceneCheckOptions, SceneCollision
from maniskill.compile.timing import time_joint_path
from maniskill.compile.trajectory_errors import TimingFailed
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]


def risk_of(
    step: GroundedStep,
    found: SceneCollision,
    opts: SceneCheckOptions,
    replans: int,
    model: RobotModel | None = None,
    path: JointPath | None = None,
) -> CollisionRisk:
    """The `CollisionRisk` of a collision found in `step` on `path`, after `replans`
    replans; given the model and the path, its time is worked out when asked for."""
    when = None
    if model is not None and path is not None and found.configuration is not None:
        configuration, segment = found.configuration, found.segment

        def when() -> float | None:
            return time_of(model, path, configuration, segment)

    return CollisionRisk(
        step.index,
        found.link,
        found.obstacle,
        found.sample,
        found.stage,
        found.distance,
        opts.margin,
        replans,
        when,
    )


def time_of(
    model: RobotModel, path: JointPath, configuration: Vector, segment: int | None = None
) -> float | None:
    """When the timed trajectory of `path` (default timing) comes nearest to the arm joints
    `configuration` [s], within segment `segment` if given (a path that comes back the way it
    went meets the same joints twice); None if the path cannot be timed."""
    through = path if segment is None else replace(path, segments=path.segments[: segment + 1])
    try:
        trajectory = time_joint_path(model, through)
        first = 0
        if segment:
            before = replace(path, segments=path.segments[:segment])
            first = time_joint_path(model, before).sample_count - 1
    except TimingFailed:
        return None
    gaps = np.max(np.abs(trajectory.positions[first:] - configuration), axis=1)
    return float(trajectory.times[first + int(np.argmin(gaps))])
