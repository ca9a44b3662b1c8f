"""One `msf ground`: an instruction planned, filled and every atomic step grounded on the
scene as laid out for a seed, with nothing moved; the clouds the oracle samples and,
when asked for, the robot's camera views of that same world.

It reuses `msf run`'s pieces (`run_session`, `Runtime.prepare` and `Runtime.fill`), so
step 0 is grounded on exactly the world `msf run` grounds it on (after the same settle).
Later steps are grounded on that initial world too, before any motion: a Place's target
is seen where it stands before the Pick, and a held object where it lay.
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from maniskill.backends.mujoco.mujoco_backend import MujocoBackend
from maniskill.execute.execution_state import ExecutionState
from maniskill.execute.object_names import SceneObjects
from maniskill.execute.run_session import SETTLE
from maniskill.execute.runtime import RunOptions, Runtime
from maniskill.execute.task_request import TaskRequest
from maniskill.fill.agent import Agent
from maniskill.library import SkillLibrary
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.grounder import Grounding
from maniskill.perception.observation import Observation
from maniskill.perception.oracle_grounder import OracleGrounder
from maniskill.plan.program import Program
from maniskill.robot.robot_model import RobotModel
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec


@dataclass(frozen=True)
class GroundRequest(TaskRequest):
    """What `msf ground` was asked: a `TaskRequest` (ablation `none` or `a1`) and the scale
    (0 < scale <= 1) of the camera images to render (None: render none)."""

    views: float | None = 1.0


@dataclass(frozen=True, eq=False)
class GroundReport:
    """The program, its object names → scene ids, one grounding per atomic step (in
    order), every scene object's coloured cloud and the camera views (None: not asked)."""

    request: GroundRequest
    program: Program
    names: dict[str, str]
    groundings: tuple[Grounding, ...]
    clouds: tuple[ColouredCloud, ...]
    observation: Observation | None


def ground_instruction(request: GroundRequest, library: SkillLibrary, model: RobotModel,
                       agent: Agent) -> GroundReport:
    """Plans, fills and grounds every atomic step of `request.instruction` (see the module
    docstring), then renders the cameras if asked.

    Raises:
        UnknownSceneError, SceneFileError: the scene cannot be found or built.
        PlanError, ObjectNameError, FillError: bad input.
        GroundingFailed: a step cannot be grounded (exit code 2; it names the step).
        SceneRenderError: the views were asked for and there is no offscreen GL context.
    """
    objects_library = load_object_library()
    spec = load_scene_spec(find_scene(request.scene), objects_library)
    scene = build_scene(spec, request.seed, objects_library)
    objects = SceneObjects(spec.name, {p.id: objects_library.get(p.object)
                                       for p in spec.objects})
    backend = MujocoBackend(scene, model)
    grounder = OracleGrounder(scene, model.spec.workspace.table_height)
    options = RunOptions(seed=request.seed, ablation=request.ablation,
                         artifacts=request.artifacts)
    runtime = Runtime(library, model, backend, grounder, agent, spec, objects, options)
    program, names, _ = runtime.prepare(request.instruction)
    fills = runtime.fill(program)
    backend.settle(SETTLE)
    state = runtime.measured(ExecutionState.initial(backend.joint_positions(),
                                                    backend.gripper_openings()))
    observation = backend.observe()
    # The request as `msf run` builds it (the roles' scene ids, A1's withheld contract).
    groundings = tuple(
        grounder.ground(runtime.request(program, index, names, fills), observation, state)
        for index in range(len(program.atomic)))
    clouds = tuple(sample_cloud(scene, instance) for instance in scene.instances)
    views = None
    if request.views is not None:
        from maniskill.sim.camera_rig import CameraRig

        with CameraRig(scene, model, scale=request.views) as rig:
            views = rig.capture()
    return GroundReport(request, program, names, groundings, clouds, views)


def _vector(values: np.ndarray, scale: float, digits: int) -> str:
    """`(x, y, z)` of `values` times `scale`, rounded to `digits` (never a "-0.0")."""
    return "(" + ", ".join(f"{round(float(v) * scale, digits) + 0.0:.{digits}f}"
                           for v in values) + ")"


def describe_grounding(grounding: Grounding) -> list[str]:
    """The lines `msf ground` prints for one step: its index, skill, mode and objects, each
    keypoint's label, position [mm] in base_link and unit normal, and the grounder's
    notes."""
    step = grounding.step
    mode = f" ({step.mode})" if step.mode else ""
    roles = [f"{role} {geometry.name}" for role, geometry in (("held", step.held),
                                                              ("target", step.target))
             if geometry is not None]
    lines = [f"step {step.index} {step.skill}{mode}: {', '.join(roles) or 'no object'}; "
             f"grounder {grounding.grounder}"]
    width = max((len(k.label) for k in step.keypoints), default=0)
    for keypoint in step.keypoints:
        normal = "none" if keypoint.normal is None else _vector(keypoint.normal, 1.0, 2)
        lines.append(f"  {keypoint.label:<{width}}  at {_vector(keypoint.position, 1000.0, 1)}"
                     f" mm  normal {normal}")
    if not step.keypoints:
        lines.append("  no keypoints")
    lines.extend(f"  note: {note}" for note in grounding.notes)
    return lines


def ground_files(report: GroundReport, glb: Path, pictures: Path | None
                 ) -> tuple[dict[Path, bytes], list[str]]:
    """Every file to write, all made in memory before the first is written: the GLB of
    every step at `glb`, and in the folder `pictures` (None: none) one PNG per step with
    keypoints and per camera, `step<k>_<Skill>_<camera>.png`; and a line per keypoint a
    picture could not show.

    Raises:
        ValueError: `pictures` given but the report has no views (rendered without them).
    """
    from maniskill.perception.grounding_scene_export import grounding_glb
    from maniskill.perception.keypoint_overlay import draw_keypoints, label_colours

    steps = [g.step for g in report.groundings]
    colours = label_colours(k.label for step in steps for k in step.keypoints)
    files = {glb: grounding_glb(report.clouds, steps, colours)}
    hidden: list[str] = []
    if pictures is None:
        return files, hidden
    if report.observation is None:
        raise ValueError("pictures asked for, but the report has no camera views")
    for step in (s for s in steps if s.keypoints):
        for view in report.observation.views:
            picture = draw_keypoints(view, step, colours)
            path = pictures / f"step{step.index}_{step.skill}_{view.name}.png"
            files[path] = picture.png
            hidden.extend(f"{path.name}: {p.label} not drawn ({p.visibility})"
                          for p in picture.hidden)
    return files, hidden
