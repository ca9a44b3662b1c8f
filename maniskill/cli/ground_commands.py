"""`msf ground "INSTRUCTION"`: every atomic step grounded, shown as a GLB and camera views."""

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from maniskill.cli.fill_commands import AgentChoice, make_agent
from maniskill.cli.options import check_output_file, seed_option
from maniskill.cli.reporting import reported_errors
from maniskill.cli.run_commands import GrounderChoice


class GroundAblation(StrEnum):
    """The ablations that change what a grounder is shown."""

    none = "none"
    a1 = "a1"


def _check_folder(path: Path | None, option: str) -> None:
    """Refuses, before anything runs, a picture folder that is a file or whose parent does
    not exist (the folder itself is made); exit code 1."""
    if path is None:
        return
    problem = None
    if path.exists() and not path.is_dir():
        problem = "is not a folder"
    elif not path.parent.is_dir():
        problem = f"folder '{path.parent}' does not exist"
    if problem is not None:
        typer.echo(f"error: {option} {path}: {problem}", err=True)
        raise typer.Exit(1)


def ground_command(
    instruction: Annotated[str, typer.Argument(help="What to do, e.g. \"pick the red lego "
                                               "and place it into the black cup\".")],
    glb: Annotated[Path, typer.Option("--glb", help="The GLB file to write: every object's "
                                      "cloud and box, every step's keypoints and normals "
                                      "(its folder must exist).")],
    scene: Annotated[str, typer.Option("--scene", help="A shipped scene (msf scene list) or "
                                       "a scene file.")] = "tabletop",
    seed: Annotated[int, seed_option("Seed of the layout.")] = 0,
    grounder: Annotated[GrounderChoice, typer.Option(
        "--grounder", help="oracle: exact clouds of the simulated objects.")] =
        GrounderChoice.oracle,
    ablation: Annotated[GroundAblation, typer.Option(
        "--ablation", help="a1: the grounder is not shown the contract (keypoint labels "
        "only).")] = GroundAblation.none,
    png: Annotated[Path | None, typer.Option(
        "--png", help="Write one PNG per step with keypoints and per camera here (made if "
        "missing), named step<k>_<Skill>_<camera>.png.")] = None,
    scale: Annotated[float, typer.Option(
        "--scale", min=0.05, max=1.0, help="Scale of the camera images (1: head 1280x720, "
        "wrist 640x360).")] = 1.0,
    agent: Annotated[AgentChoice, typer.Option(
        "--agent", help="Who fills: the offline agent, or Claude (needs ANTHROPIC_API_KEY).")] =
        AgentChoice.offline,
    artifacts: Annotated[Path, typer.Option("--artifacts", help="Where filled artifacts are "
                                            "cached (read, and written on a miss).")] =
        Path("skills/filled"),
) -> None:
    """Plan and fill an instruction as msf run does, and ground every atomic step on the
    scene as laid out for --seed (after msf run's settle), printing each step's keypoints
    (label, position [mm] in base_link, normal) and the grounder's notes.

    Nothing moves: every step is grounded on that initial world, so later steps see the
    world before any motion (a Place's target where it stands before the Pick, the held
    object where it lay). The GLB has all steps, one node per step; --png draws each
    step's keypoints, labelled, on every camera's view, projected with its calibration
    (those behind the camera or outside the image are not drawn, and are listed).

    Exit code 0 when every step was grounded and the files written, 2 when a step cannot be
    grounded (it is named; nothing is written), 1 for bad input (an unknown scene or
    object, an instruction the planner refuses).
    """
    check_output_file(glb, "--glb", ".glb")
    _check_folder(png, "--png")
    from maniskill.artifacts.atomic_write import write_atomic_bytes
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.execute.ground_session import (
        GroundRequest,
        describe_grounding,
        ground_files,
        ground_instruction,
    )
    from maniskill.robot.robot_model import load_robot_model

    request = GroundRequest(instruction, scene, seed, grounder.value, agent.value,
                            ablation.value, artifacts, views=None if png is None else scale)
    with reported_errors():
        library = load_skill_library(None).library
        report = ground_instruction(request, library, load_robot_model(),
                                    make_agent(agent.value, None))
        for grounding in report.groundings:
            typer.echo("\n".join(describe_grounding(grounding)))
        files, hidden = ground_files(report, glb, png)
        for line in hidden:
            typer.echo(line)
        for path, data in files.items():
            write_atomic_bytes(path, data)
    typer.echo(f"wrote {glb}" + ("" if png is None else
                                 f" and {len(files) - 1} pictures in {png}"))
