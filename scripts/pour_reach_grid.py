"""Where can the R1-Lite pour? Compiles "pour the bead cup into the brown box" on a grid of
cup and box positions (synthetic grounding, seed 0) and prints which compile, and why the
others fail. docs/compiler.md ("Side grasps") quotes its count.

    python scripts/pour_reach_grid.py
"""

import collections
import itertools
import tempfile
from pathlib import Path

import numpy as np

from maniskill.compile.program_compiler import ProgramCompiler
from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import load_library
from maniskill.exceptions import CompileError
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.perception.synthetic_grounding import Cylinder, ground_program
from maniskill.plan.planner import Planner
from maniskill.robot.robot_model import load_robot_model

CUP_X = (0.36, 0.42)
CUP_Y = (-0.16, -0.08, 0.0, 0.08, 0.16)
BOX_X = (0.42, 0.50, 0.58)
BOX_Y = (-0.20, -0.10, 0.0, 0.10, 0.20)
MIN_GAP = 0.14  # [m] between the centres: room for the 14 cm-wide hand


def main() -> None:
    library = load_library(default_sources()).library
    model = load_robot_model()
    compiler = ProgramCompiler(library, model)
    program = Planner(library).plan("pour the bead cup into the brown box")
    compiled: list[tuple[float, float, float, float, list[str]]] = []
    reasons: collections.Counter[str] = collections.Counter()
    tried = 0
    with tempfile.TemporaryDirectory() as folder:
        for cx, cy, bx, by in itertools.product(CUP_X, CUP_Y, BOX_X, BOX_Y):
            if np.hypot(cx - bx, cy - by) < MIN_GAP:
                continue
            tried += 1
            objects = [
                Cylinder("bead cup", cx, cy, 0.035, 0.09),
                Cylinder("brown box", bx, by, 0.07, 0.07),
            ]
            steps, _ = ground_program(
                program, library, {c.name: c for c in objects}, OfflineAgent(), Path(folder)
            )
            try:
                result = compiler.compile(steps)
            except CompileError as error:
                last = str(error).split("; ")[-1]
                reasons[last.split(" m in base_link")[0].split(" (margin")[0][:90]] += 1
                continue
            compiled.append(
                (cx, cy, bx, by, [f"{s.arm}-parks" if s.parking else s.arm for s in result.steps])
            )
    print(f"{len(compiled)} of {tried} layouts compile")
    for cx, cy, bx, by, arms in compiled:
        print(f"  cup ({cx:.2f}, {cy:+.2f})  box ({bx:.2f}, {by:+.2f})  arms {' '.join(arms)}")
    print("most common last reasons of the others:")
    for reason, count in reasons.most_common(6):
        print(f"  {count:3d}  {reason}")


if __name__ == "__main__":
    main()
