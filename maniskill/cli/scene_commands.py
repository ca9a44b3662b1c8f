"""`msf scene`: the shipped scenes, and a picture of one."""

import dataclasses
import json
from pathlib import Path
from typing import Annotated, Any

import typer

from maniskill.cli.options import check_output_file, seed_option
from maniskill.cli.reporting import MsfGroup, reported_errors

scene_app = typer.Typer(
    help="The MuJoCo tabletop scenes: list them, or render one.",
    no_args_is_help=True,
    cls=MsfGroup,
)


@scene_app.command("list")
def list_command(
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """The scenes of examples/scenes/ with their objects: id, library object, group, and
    whether it stands at a fixed place."""
    from maniskill.sim.objects.object_library import load_object_library
    from maniskill.sim.scene_spec import find_scene, load_scene_spec, scene_names

    with reported_errors():
        library = load_object_library()
        specs = [load_scene_spec(find_scene(name), library) for name in scene_names()]
    scenes: list[dict[str, Any]] = [
        {
            "name": spec.name,
            "description": spec.description,
            "tasks": list(spec.tasks),
            "objects": [
                {
                    "id": p.id,
                    "object": p.object,
                    "group": library.get(p.object).group,
                    "fixed": p.position is not None,
                }
                for p in spec.objects
            ],
            "success": [_success_data(t) for t in spec.success],
        }
        for spec in specs
    ]
    if as_json:
        typer.echo(json.dumps({"scenes": scenes}, indent=2))
        return
    for scene in scenes:
        typer.echo(f"{scene['name']}: {scene['description']}")
        width = max((len(o["id"]) for o in scene["objects"]), default=0)
        for o in scene["objects"]:
            fixed = ", fixed" if o["fixed"] else ""
            typer.echo(f"  {o['id']:<{width}}  object {o['object']}, group {o['group']}{fixed}")


def _success_data(entry: Any) -> dict[str, Any]:
    """A task's success predicate as plain data: its name and its parameters."""
    predicate = entry.predicate
    fields = (
        {k: v for k, v in dataclasses.asdict(predicate).items()}
        if dataclasses.is_dataclass(predicate) and not isinstance(predicate, type)
        else {}
    )
    return {"task": entry.task, "predicate": predicate.name, "parameters": fields}


@scene_app.command("show")
def show_command(
    name: Annotated[
        str, typer.Argument(help="A scene name (see `msf scene list`) or a scene YAML file.")
    ],
    out: Annotated[Path, typer.Option("--out", help="The PNG file to write (its folder must "
                                      "exist).")],
    seed: Annotated[int, seed_option("The layout's random seed.")] = 0,
    width: Annotated[
        int, typer.Option("--width", min=16, max=1280, help="Image width [px].")
    ] = 640,
    height: Annotated[
        int, typer.Option("--height", min=16, max=720, help="Image height [px].")
    ] = 480,
    view: Annotated[
        str,
        typer.Option(
            "--view", help="overview (robot and table) or close (the objects from above)."
        ),
    ] = "overview",
    settle: Annotated[
        float, typer.Option("--settle", min=0.0, help="Seconds simulated before the picture.")
    ] = 0.5,
) -> None:
    """Lay scene NAME out for --seed, let it settle and write a picture of it to --out.

    Rendering is offscreen MuJoCo (MUJOCO_GL=egl or osmesa without a display); the PNG is
    written with the standard library.
    """
    from maniskill.sim.png_image import write_png
    from maniskill.sim.scene_builder import build_scene
    from maniskill.sim.scene_errors import UnknownObjectError
    from maniskill.sim.scene_render import VIEWS, render_overview
    from maniskill.sim.scene_spec import find_scene, load_scene_spec

    check_output_file(out, "--out", ".png")
    with reported_errors():
        if view not in VIEWS:
            raise UnknownObjectError(view, VIEWS, kind="view")
        scene = build_scene(load_scene_spec(find_scene(name)), seed)
        scene.settle(settle)
        write_png(out, render_overview(scene, width, height, VIEWS[view]))
    typer.echo(
        f"wrote {out} ({width}x{height}, scene {scene.spec.name}, seed {seed}, "
        f"objects: {', '.join(scene.spec.ids)})"
    )
