"""`msf trajectory`: a grounded program → validated, timed joint trajectories on disk."""

import json
from pathlib import Path
from typing import Annotated

import typer

from maniskill.cli.options import LibraryOption, seed_option
from maniskill.cli.reporting import reported_errors


def trajectory_command(
    grounded: Annotated[
        Path,
        typer.Argument(metavar="GROUNDED.yaml", help="A grounded program (kind GroundedProgram)."),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder.")] = Path("build/trajectories"),
    seed: Annotated[int, seed_option("Seed of the sampled offsets and tolerances.")] = 0,
    speed_scale: Annotated[
        float,
        typer.Option(
            "--speed-scale",
            min=0.05,
            max=1.0,
            help="Scales robot.yaml's operating velocity and acceleration.",
        ),
    ] = 1.0,
    library: LibraryOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """Compile a grounded program into validated, timed joint trajectories.

    Each atomic step gets an arm (by reachability), Cartesian waypoints from its filled
    template, IK, TOPPRA timing and the safety checks, and is written to
    OUT/step-NN-SKILL.yaml (summary) and .npz (samples). Exit code 1 for a bad file,
    2 when a step cannot be done (the step and the reason are printed).
    """
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.compile.grounded_program_io import load_grounded_program
    from maniskill.compile.program_compiler import ProgramCompiler
    from maniskill.compile.timing import TimingOptions
    from maniskill.compile.trajectory_compiler import CompileOptions
    from maniskill.compile.trajectory_io import write_trajectory
    from maniskill.compile.world_state import WorldState
    from maniskill.robot.robot_model import load_robot_model

    with reported_errors():
        skills = load_skill_library(library).library
        steps, holding, _ = load_grounded_program(grounded, skills)
        options = CompileOptions(timing=TimingOptions(speed_scale=speed_scale))
        compiler = ProgramCompiler(skills, load_robot_model(), options, seed=seed)
        program = compiler.compile(steps, WorldState.at_start(compiler.model, None, holding,
                                                              steps))
        rows = []
        for compiled in program.steps:
            name = f"step-{compiled.step.index:02d}-{compiled.step.skill}"
            files = write_trajectory(compiled.compiled.trajectory, out, name)
            trajectory = compiled.compiled.trajectory
            rows.append(
                {
                    "index": compiled.step.index,
                    "skill": compiled.step.skill,
                    "arm": compiled.arm,
                    "duration_s": round(trajectory.duration, 4),
                    "samples": trajectory.sample_count,
                    "summary": str(files.summary),
                    "npz": str(files.samples),
                }
            )
    total = round(sum(c.compiled.trajectory.duration for c in program.steps), 4)
    if as_json:
        typer.echo(json.dumps({"steps": rows, "duration_s": total}, indent=2))
        return
    for row in rows:
        typer.echo(
            f"  {row['index']:>2}  {row['skill']:<8} {row['arm']:<5} {row['duration_s']:6.2f} s  "
            f"{row['samples']:>5} samples  {row['summary']}"
        )
    typer.echo(f"{len(rows)} trajectories, {total:.2f} s in all, written to {out}")
