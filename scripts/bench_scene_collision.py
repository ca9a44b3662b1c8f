"""Times the scene-collision check on every step of the example grounded programs.

    python scripts/bench_scene_collision.py [examples/grounded/*.yaml]

Compiles each program (arm assignment included), then checks each step's joint path against
its scene (`find_scene_collision`, intended contacts from the DSL) and prints, per step, the
samples checked, the median time over repeats, the intended contacts met and any collision.
"""

import sys
import time
from pathlib import Path

from maniskill.compile.grounded_program_io import load_grounded_program
from maniskill.compile.program_compiler import ProgramCompiler
from maniskill.compile.scene_check_records import intended_contacts
from maniskill.compile.scene_collision import find_scene_collision
from maniskill.compile.world_state import WorldState
from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import load_library
from maniskill.robot.robot_model import load_robot_model

REPEATS = 20


def main(files: list[Path]) -> None:
    library = load_library(default_sources()).library
    model = load_robot_model()
    costs: list[float] = []
    for file in files:
        steps, holding, _ = load_grounded_program(file, library)
        program = ProgramCompiler(library, model).compile(
            steps, WorldState.at_start(model, None, holding, steps)
        )
        print(file)
        for compiled in program.steps:
            step, plan, path = compiled.step, compiled.plan, compiled.compiled.path
            intended = intended_contacts(library, step)
            times = []
            for _ in range(REPEATS):
                started = time.perf_counter()
                report = find_scene_collision(model, path, step, plan, intended=intended)
                times.append(time.perf_counter() - started)
            times.sort()
            ms = times[len(times) // 2] * 1000.0
            costs.append(ms)
            allowed = ", ".join(f"{a.link}/{a.obstacle} ({a.reason})" for a in report.allowed)
            print(f"  {step.index:2d} {step.skill:8s} {report.samples:4d} samples {ms:6.2f} ms"
                  f"  allowed: {allowed or '-'}  collision: {report.collision}")
    costs.sort()
    print(f"{len(costs)} steps: median {costs[len(costs) // 2]:.2f} ms, max {costs[-1]:.2f} ms")


if __name__ == "__main__":
    main([Path(a) for a in sys.argv[1:]] or sorted(Path("examples/grounded").glob("*.yaml")))
