"""Measures the robot's reach map with the compiler's IK and writes it.

    python -m maniskill.compile.reach_survey [--check]

For each of robot.yaml's torso postures, each arm and each node of a 4 cm grid over the
table (`maniskill/sim/reach_map.py` says what is measured), `ArmIK` solves from home's arm
joints with the torso at the posture, within the compiler's usual waypoint tolerances.
Deterministic (every IK start is seeded); about four minutes on two cores, so it runs in
two processes. `--check` solves nothing: it exits 1 when the shipped map was measured for
other robot files (tests/compile/test_reach_survey.py also re-solves a sample of nodes).
"""

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import NoReturn

import numpy as np
from numpy.typing import NDArray

from maniskill.artifacts.atomic_write import write_atomic
from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.exceptions import ManiskillError
from maniskill.robot import RobotModel, load_robot_model
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.pose import Pose
from maniskill.sim.reach_map import (
    REACH_KINDS,
    ReachGrid,
    ReachKind,
    ReachMap,
    ReachSurveySettings,
    load_reach_map,
    reach_map_path,
    robot_files_hash,
)

Vector = NDArray[np.float64]

#: The grid: x 0.22..0.66 m, y -0.50..0.50 m, 4 cm apart (the table in front of the robot).
SURVEY_GRID = ReachGrid(x0=0.22, y0=-0.50, cell=0.04, nx=12, ny=26)
#: Grasp centres of the suites' objects lie 2..8 cm over the table; carries pass about
#: 20 cm over it (a box's rim plus the held object); side grasps take bodies at mid-height.
SURVEY_SETTINGS = ReachSurveySettings(
    grasp_height=0.04, carry_height=0.20, side_height=0.08,
    yaws_deg=(0.0, 30.0, 60.0, 90.0, 120.0, 150.0),
    position_tolerance=0.005, orientation_tolerance_deg=3.0, restarts=4)


@dataclass(frozen=True)
class SurveyJob:
    """One posture's and one arm's part of the survey."""

    posture: str
    arm: str


def tool_rotations(kind: ReachKind, node: tuple[float, float], shoulder: Vector,
                   settings: ReachSurveySettings) -> list[NDArray[np.float64]]:
    """The tool rotations a node is tried with: per yaw, pointing down, the closing axis
    at that yaw and its twin (top_down, carry); level from the shoulder toward the node,
    the closing axis horizontal, and its twin (side)."""
    down = np.array([0.0, 0.0, -1.0])
    if kind == "side":
        toward = np.array([node[0] - shoulder[0], node[1] - shoulder[1], 0.0])
        approach = toward / float(np.linalg.norm(toward))
        closing = np.cross([0.0, 0.0, 1.0], approach)
        return [np.column_stack([approach, c, np.cross(approach, c)]) for c in (closing, -closing)]
    rotations = []
    for yaw in np.radians(settings.yaws_deg):
        closing = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        rotations.append(np.column_stack([down, closing, np.cross(down, closing)]))
    return rotations


def survey_node(model: RobotModel, ik: ArmIK, q: Vector, kind: ReachKind,
                node: tuple[float, float], settings: ReachSurveySettings) -> int:
    """What the map holds for one node: the yaws reached (either twin), or 0/1 (side)."""
    table = model.spec.workspace.table_height
    height = {"top_down": settings.grasp_height, "carry": settings.carry_height,
              "side": settings.side_height}[kind]
    position = np.array([node[0], node[1], table + height])
    shoulder = model.frame_pose(q, f"{ik.arm}_arm_link1").position
    rotations = tool_rotations(kind, node, shoulder, settings)
    pairs = ([rotations] if kind == "side"
             else [[r, r @ np.diag([1.0, -1.0, -1.0])] for r in rotations])
    reached = 0
    for twins in pairs:
        for rotation in twins:
            try:
                ik.solve(Pose("tcp", "base_link", position, rotation),
                         settings.position_tolerance,
                         np.radians(settings.orientation_tolerance_deg), q, refine=False)
            except IKFailed:
                continue
            reached += 1
            break
    return reached


def posture_q(model: RobotModel, posture: str) -> Vector:
    """Home with the torso at `posture`."""
    q = np.array(model.home, dtype=float)
    q[list(model.group_indices("torso"))] = model.spec.torso_postures[posture]
    return q


def survey_job(job: SurveyJob) -> dict[str, NDArray[np.int8]]:
    """Every kind's counts over the grid for one posture and arm."""
    model = load_robot_model()
    settings, grid = SURVEY_SETTINGS, SURVEY_GRID
    ik = ArmIK(model, job.arm, IKOptions(restarts=settings.restarts))
    q = posture_q(model, job.posture)
    out: dict[str, NDArray[np.int8]] = {}
    for kind in REACH_KINDS:
        counts = np.zeros((grid.nx, grid.ny), dtype=np.int8)
        for i, j in grid.nodes():
            counts[i, j] = survey_node(model, ik, q, kind, grid.node(i, j), settings)
        out[kind] = counts
    return out


def survey(workers: int = 2) -> ReachMap:
    """The reach map of the shipped robot, measured now.

    Raises:
        RobotModelError: the robot files cannot be loaded.
    """
    model = load_robot_model()
    jobs = [SurveyJob(p, a) for p in model.spec.torso_postures for a in ARM_SIDES]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(survey_job, jobs))
    counts: dict[tuple[str, str, str], np.ndarray] = {}
    for job, found in zip(jobs, results, strict=True):
        for kind in REACH_KINDS:
            counts[(job.posture, job.arm, kind)] = found[kind]
    hand = model.spec.geometry.boxes[f"{ARM_SIDES[0]}_gripper_link"][0]
    return ReachMap(SURVEY_GRID, SURVEY_SETTINGS, counts, robot_files_hash(),
                    round(2 * hand.half[1], 6), round(2 * hand.half[2], 6))


class _Parser(argparse.ArgumentParser):
    """Bad arguments exit 1, as all of the project's bad input does (argparse's is 2)."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(1, f"{self.prog}: error: {message}\n")


def main(argv: list[str] | None = None) -> int:
    """The command line (see the module docstring)."""
    parser = _Parser(prog="python -m maniskill.compile.reach_survey",
                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 when the shipped map is stale; solve nothing")
    args = parser.parse_args(argv)
    try:
        if args.check:
            load_reach_map().check_robot()
            print("reach map up to date")
            return 0
        found = survey()
        path = reach_map_path()
        write_atomic(path, found.as_yaml())
        print(f"wrote {path}")
    except ManiskillError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
