"""Cartesian plan → validated, timed joint trajectory: joint path, timing, safety, in turn."""

import functools
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.joint_path import JointPath, JointPathOptions, plan_joint_path
from maniskill.compile.safety import SafetyOptions, SafetyReport, validate_trajectory
from maniskill.compile.timing import (
    ConstantVelocityTiming,
    TimingOptions,
    constant_velocity_timing,
    time_joint_path,
)
from maniskill.compile.trajectory import Trajectory
from maniskill.compile.waypoint import CartesianPlan
from maniskill.robot.robot_model import RobotModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class CompileOptions:
    """The options of each stage."""

    path: JointPathOptions = field(default_factory=JointPathOptions)
    timing: TimingOptions = field(default_factory=TimingOptions)
    safety: SafetyOptions = field(default_factory=SafetyOptions)


@dataclass(frozen=True, eq=False)
class CompiledTrajectory:
    """A validated trajectory with the joint path it times, the validator's report and,
    when asked for, the constant-velocity reference timing of the same path."""

    trajectory: Trajectory
    path: JointPath
    report: SafetyReport
    model: RobotModel = field(repr=False)
    timing: TimingOptions = field(repr=False)

    @functools.cached_property
    def constant_velocity(self) -> ConstantVelocityTiming:
        """The same path at one constant path speed under the same limits (made on first
        use: only benchmarks and reports need it)."""
        return constant_velocity_timing(self.model, self.path, self.timing)


def compile_plan(model: RobotModel, plan: CartesianPlan, current: Vector,
                 options: CompileOptions | None = None,
                 artifact_hashes: Mapping[str, str] | None = None) -> CompiledTrajectory:
    """Compiles `plan` from the robot's full configuration `current` [rad or m].

    Raises:
        JointPathError: a malformed plan.
        IKFailed: a waypoint cannot be reached.
        TimingFailed: a segment cannot be timed within the limits.
        UnsafeTrajectory: the timed trajectory fails a safety check.
    """
    opts = options or CompileOptions()
    path = plan_joint_path(model, plan, current, opts.path)
    return compile_path(model, path, current, opts, artifact_hashes)


def compile_path(model: RobotModel, path: JointPath, current: Vector,
                 options: CompileOptions | None = None,
                 artifact_hashes: Mapping[str, str] | None = None) -> CompiledTrajectory:
    """Times and validates a joint path already planned from `current`.

    Raises:
        TimingFailed: a segment cannot be timed within the limits.
        UnsafeTrajectory: the timed trajectory fails a safety check.
    """
    opts = options or CompileOptions()
    trajectory = time_joint_path(model, path, opts.timing, artifact_hashes)
    report = validate_trajectory(model, trajectory, current, opts.safety)
    return CompiledTrajectory(trajectory, path, report, model, opts.timing)
