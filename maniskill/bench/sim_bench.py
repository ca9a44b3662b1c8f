"""`msf bench sim`: how fast the MuJoCo world runs and how long the robot's cameras take.

Physics: each scene is built for a seed and run with the control loop (setpoints at
robot.yaml's control rate, physics at its timestep) following a small trajectory: both
shoulders (`*_arm_joint1`) and elbows (`*_arm_joint4`) swing ±0.1 rad about home at
0.5 Hz, a slow, steady motion. The figure is simulated seconds per wall second, after
0.2 s of warm-up. The default rigid-object scene (`tabletop`) has a target of at least 10x
real time; cloth scenes (by default every shipped scene that holds a cloth, e.g. the
folding towel) are reported separately, without a target, because MuJoCo's flex cloth is
much slower on a CPU.

Cameras: the wall time of one `CameraRig.capture()` of all 4 views (head RGB 1280x720 and
wrist D405 RGB-D 640x360 at scale 1, with instance segmentation and FK calibration), the
median over a few captures after one warm-up; target under 0.5 s.
"""

import math
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from maniskill.robot.joint_trajectory import JointTrajectory
from maniskill.robot.robot_model import RobotModel, load_robot_model
from maniskill.sim.camera_errors import CaptureSettingError
from maniskill.sim.camera_rig import CameraRig
from maniskill.sim.control_loop import ControlLoop
from maniskill.sim.joint_controller import JointController
from maniskill.sim.mujoco_model import MujocoRobot
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names

#: Targets of issue 3: the rigid-object scene at least this many times real time …
TARGET_REALTIME = 10.0
#: … and all 4 camera views captured in under this many seconds.
TARGET_RENDER_S = 0.5
DEFAULT_SCENE = "tabletop"
WARM_UP_S = 0.2
_SWING_JOINTS = ("left_arm_joint1", "left_arm_joint4", "right_arm_joint1", "right_arm_joint4")
_AMPLITUDE = 0.1  # [rad]
_FREQUENCY = 0.5  # [Hz]

Progress = Callable[[str], None]


@dataclass(frozen=True)
class SceneSpeed:
    """Physics speed of one scene: `simulated_s` [s] took `wall_s` [s], so it ran
    `realtime_factor` times real time; `kind` is "rigid" or "cloth"; `target` (x real time)
    and `met` are None where no target applies (cloth)."""

    scene: str
    kind: str
    seed: int
    simulated_s: float
    wall_s: float
    realtime_factor: float
    target: float | None
    met: bool | None


@dataclass(frozen=True)
class RenderTiming:
    """Wall time [s] of capturing `cameras` (image sizes `sizes`, "WxH") in `scene`: the
    median, minimum and maximum of `captures` captures, against `target_s`."""

    scene: str
    cameras: tuple[str, ...]
    sizes: tuple[str, ...]
    scale: float
    captures: int
    p50_s: float
    min_s: float
    max_s: float
    target_s: float
    met: bool


@dataclass(frozen=True)
class SimBenchResult:
    """Physics speed per scene (the rigid scene first) and the camera timing."""

    physics: tuple[SceneSpeed, ...]
    render: RenderTiming

    @property
    def met(self) -> bool:
        """Whether every target was met (cloth scenes have none)."""
        return self.render.met and all(s.met is not False for s in self.physics)

    def as_dict(self) -> dict[str, object]:
        """The result as plain data (for `--json`)."""
        return {"physics": [asdict(s) for s in self.physics], "render": asdict(self.render),
                "met": self.met}


def cloth_scenes(library: ObjectLibrary | None = None) -> tuple[str, ...]:
    """The shipped scenes that hold a cloth object, by name.

    Raises:
        SceneFileError: a shipped scene file is malformed.
    """
    library = load_object_library() if library is None else library
    found = []
    for name in scene_names():
        spec = load_scene_spec(find_scene(name), library)
        if any(library.get(p.object).body == "cloth" for p in spec.objects):
            found.append(name)
    return tuple(found)


def swing_trajectory(robot: RobotModel, duration: float) -> JointTrajectory:
    """Shoulders and elbows swinging ±0.1 rad about home at 0.5 Hz for `duration` [s],
    sampled every 50 ms (positions [rad] and velocities [rad/s])."""
    times = np.arange(0.0, duration + 0.05, 0.05)
    home = np.array([robot.home[robot.index(j)] for j in _SWING_JOINTS])
    omega = 2.0 * math.pi * _FREQUENCY
    positions = home + _AMPLITUDE * np.sin(omega * times)[:, None]
    velocities = np.repeat((_AMPLITUDE * omega * np.cos(omega * times))[:, None],
                           len(_SWING_JOINTS), axis=1)
    return JointTrajectory(_SWING_JOINTS, times, positions, velocities)


def measure_physics(scene: BuiltScene, robot: RobotModel, seconds: float, kind: str,
                    seed: int) -> SceneSpeed:
    """Runs `scene` with the control loop following the swing for `seconds` [s] (after the
    warm-up) and times it.

    Raises:
        RobotFileError: the scene's robot lacks the actuators or timestep of robot.yaml.
    """
    loop = ControlLoop(JointController(MujocoRobot(scene.model, scene.data), robot.spec))
    loop.follow(swing_trajectory(robot, WARM_UP_S + seconds))
    loop.run(WARM_UP_S)
    start_sim = loop.time
    start = time.perf_counter()
    loop.run(seconds)
    wall = time.perf_counter() - start
    simulated = loop.time - start_sim
    factor = simulated / wall
    target = TARGET_REALTIME if kind == "rigid" else None
    return SceneSpeed(scene.spec.name, kind, seed, round(simulated, 4), round(wall, 4),
                      round(factor, 2), target, None if target is None else factor >= target)


def measure_render(scene: BuiltScene, robot: RobotModel, captures: int,
                   scale: float) -> RenderTiming:
    """Times `captures` captures of all 4 views of `scene` (after one warm-up capture).

    Raises:
        SceneRenderError: no offscreen GL context.
    """
    with CameraRig(scene, robot, scale=scale) as rig:
        rig.capture()
        times = []
        for _ in range(captures):
            start = time.perf_counter()
            rig.capture()
            times.append(time.perf_counter() - start)
        cameras = rig.camera_names
        sizes = tuple(f"{c.width}x{c.height}" for c in rig.cameras)
    p50 = statistics.median(times)
    return RenderTiming(scene.spec.name, cameras, sizes, scale, captures, round(p50, 4),
                        round(min(times), 4), round(max(times), 4), TARGET_RENDER_S,
                        p50 < TARGET_RENDER_S)


def run_sim_bench(scene: str = DEFAULT_SCENE, cloth: Sequence[str] | None = None,
                  seconds: float = 2.0, captures: int = 5, scale: float = 1.0, seed: int = 0,
                  progress: Progress | None = None) -> SimBenchResult:
    """Physics speed of the rigid scene `scene` and of the `cloth` scenes (default: every
    shipped scene with a cloth), `seconds` [s] simulated each, and the capture time of all
    4 views in `scene` (`captures` times, images at `scale`), all laid out for `seed`.
    `progress(step)` is called before each step.

    Raises:
        CaptureSettingError: seconds or captures not positive, or a scale outside (0, 1].
        UnknownSceneError: a scene that is not shipped (the known ones listed).
        SceneFileError, LayoutError: a scene that cannot be built.
        SceneRenderError: no offscreen GL context (set MUJOCO_GL=egl or osmesa).
    """
    if not seconds > 0.0:
        raise CaptureSettingError("seconds", seconds, "> 0 [s]")
    if captures < 1:
        raise CaptureSettingError("captures", captures, ">= 1")
    if not 0.0 < scale <= 1.0:
        raise CaptureSettingError("scale", scale, "0 < scale <= 1")
    robot = load_robot_model()
    library = load_object_library()
    cloth_names = cloth_scenes(library) if cloth is None else tuple(cloth)
    def built(name: str, step: str) -> BuiltScene:
        if progress is not None:
            progress(f"{step} {name}")
        return build_scene(load_scene_spec(find_scene(name), library), seed, library)

    rigid = built(scene, "physics")
    physics = [measure_physics(rigid, robot, seconds, "rigid", seed)]
    physics += [measure_physics(built(name, "physics"), robot, seconds, "cloth", seed)
                for name in cloth_names]
    if progress is not None:
        progress(f"cameras {scene}")
    render = measure_render(rigid, robot, captures, scale)
    return SimBenchResult(tuple(physics), render)
