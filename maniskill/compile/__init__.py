"""The compiler: grounded templates → Cartesian waypoints → IK → timed joint trajectories."""

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.compile.program_compiler import CompiledProgram, ProgramCompiler, StepFailed
from maniskill.compile.template_instantiation import TemplateInstantiator
from maniskill.compile.trajectory import Trajectory
from maniskill.compile.trajectory_compiler import CompileOptions, compile_plan
from maniskill.compile.waypoint import CartesianPlan, Waypoint

__all__ = [
    "CartesianPlan",
    "CompileOptions",
    "CompiledProgram",
    "GroundedKeypoint",
    "GroundedStep",
    "ObjectGeometry",
    "ProgramCompiler",
    "StepFailed",
    "TemplateInstantiator",
    "Trajectory",
    "Waypoint",
    "compile_plan",
]
