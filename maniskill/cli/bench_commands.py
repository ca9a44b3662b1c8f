"""`msf bench ...`: the benchmarks, with their figures."""

import json
from pathlib import Path
from typing import Annotated

import typer

from maniskill.cli.options import seed_option
from maniskill.cli.reporting import MsfGroup, reported_errors

bench_app = typer.Typer(
    help="Benchmarks with the figures quoted in docs/ (run them on your machine).",
    no_args_is_help=True,
    cls=MsfGroup,
)


@bench_app.command("dsl")
def bench_dsl(
    paths: Annotated[
        list[Path] | None,
        typer.Argument(
            help="Sources to compile (default: as `msf compile`).", show_default=False, exists=True
        ),
    ] = None,
    runs: Annotated[int, typer.Option("--runs", min=1, max=1000, help="Fresh processes.")] = 20,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """Time `msf compile` as a fresh process (target: p50 under 0.5 s)."""
    import subprocess

    from maniskill.bench.dsl_bench import run_dsl_bench
    from maniskill.cli.library_sources import library_sources, load_skill_library

    sources = library_sources(paths)
    with reported_errors():
        load_skill_library(sources)  # bad sources: a clear error here, not a failed subprocess
    try:
        if as_json:
            result = run_dsl_bench(sources, runs)
        else:
            with typer.progressbar(length=runs, label="msf compile", file=None) as bar:
                result = run_dsl_bench(sources, runs, progress=lambda _: bar.update(1))
    except subprocess.CalledProcessError as error:
        typer.echo(f"error: {error.cmd[0]} failed:\n{error.stderr.decode()}", err=True)
        raise typer.Exit(1) from None
    if as_json:
        typer.echo(json.dumps(result.as_dict(), indent=2))
        return
    verdict = "met" if result.met else "MISSED"
    typer.echo(f"{result.command}: {result.runs} fresh processes")
    typer.echo(
        f"  p50 {result.p50_s:.3f} s  p90 {result.p90_s:.3f} s  min {result.min_s:.3f} s  "
        f"max {result.max_s:.3f} s  (target p50 < {result.target_s} s: {verdict})"
    )
    parts = ", ".join(f"{k} {v:.1f} ms" for k, v in result.breakdown_ms.items())
    typer.echo(f"  where the time goes: {parts}")


@bench_app.command("sim")
def bench_sim(
    scene: Annotated[str, typer.Option("--scene", help="The rigid-object scene.")] = "tabletop",
    cloth: Annotated[
        list[str] | None,
        typer.Option("--cloth", help="A cloth scene (repeatable; default: every shipped one)."),
    ] = None,
    seconds: Annotated[
        float, typer.Option("--seconds", min=0.01, help="Seconds simulated per scene.")
    ] = 2.0,
    captures: Annotated[
        int, typer.Option("--captures", min=1, max=100, help="Timed captures of the 4 views.")
    ] = 5,
    scale: Annotated[
        float, typer.Option("--scale", min=0.05, max=1.0, help="Image size factor.")
    ] = 1.0,
    seed: Annotated[int, seed_option("The layouts' random seed.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """Simulated seconds per wall second with the control loop running (rigid scene: target
    10x real time; cloth scenes reported), and the time to capture all 4 camera views
    (target under 0.5 s). Renders offscreen: set MUJOCO_GL=egl or osmesa without a display."""
    from maniskill.bench.sim_bench import run_sim_bench

    def report(step: str) -> None:
        if not as_json:
            typer.echo(f"  {step} …", err=True)

    with reported_errors():
        result = run_sim_bench(scene, cloth, seconds, captures, scale, seed, progress=report)
    if as_json:
        typer.echo(json.dumps(result.as_dict(), indent=2))
        return
    for speed in result.physics:
        if speed.target is None:
            verdict = "no target (cloth)"
        else:
            verdict = f"target >= {speed.target:g}x: {'met' if speed.met else 'MISSED'}"
        typer.echo(
            f"physics {speed.scene} ({speed.kind}): {speed.realtime_factor:.1f}x real time "
            f"({speed.simulated_s:g} s simulated in {speed.wall_s:.3f} s; {verdict})"
        )
    render = result.render
    typer.echo(
        f"cameras {render.scene}: {', '.join(render.cameras)} ({', '.join(render.sizes)}): "
        f"p50 {render.p50_s:.3f} s  min {render.min_s:.3f} s  max {render.max_s:.3f} s over "
        f"{render.captures} captures (target < {render.target_s:g} s: "
        f"{'met' if render.met else 'MISSED'})"
    )


@bench_app.command("compile")
def bench_compile(
    seeds: Annotated[
        int, typer.Option("--seeds", min=1, max=50, help="Layouts per scene (seeds 0..N-1).")
    ] = 5,
    suites: Annotated[
        list[str] | None,
        typer.Option("--suite", help="Only this suite's tasks (repeatable; default: all)."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """The suites' tasks on seeded layouts of their scenes, grounded by the oracle on the
    initial world and compiled open-loop from home: the share that compiles, p50/p99 per
    atomic skill with a failed step as a miss (targets 30 ms / 150 ms), Task C (1.5 s)."""
    from maniskill.bench.compile_bench import run_compile_bench, summary_lines
    from maniskill.cli.library_sources import load_skill_library
    from maniskill.robot.robot_model import load_robot_model

    def report(layout: str) -> None:
        if not as_json:
            typer.echo(f"  {layout} …", err=True)

    with reported_errors():
        library = load_skill_library(None).library
        model = load_robot_model()
        result = run_compile_bench(library, model, seeds, suites, progress=report)
    if as_json:
        typer.echo(json.dumps(result.as_dict(), indent=2))
        return
    for line in summary_lines(result):
        typer.echo(line)


@bench_app.command("ground")
def bench_ground(
    seeds: Annotated[
        int, typer.Option("--seeds", min=1, max=50, help="Layouts per scene (seeds 0..N-1).")
    ] = 3,
    only: Annotated[
        list[str] | None,
        typer.Option("--object", help="Only the artifacts acting on this library object "
                     "(repeatable; default: all)."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """The keypoint resolver on the oracle's clouds of every shipped artifact's suite scenes,
    against reference keypoints from the object library's part geometry: error (target p50
    <= 3 mm), normals (p50 <= 10 deg), fallbacks, refusals, time per step (p95 <= 20 ms)."""
    from maniskill.bench.ground_bench import run_ground_bench
    from maniskill.cli.library_sources import load_skill_library

    with reported_errors():
        library = load_skill_library(None).library

    def report(layout: str) -> None:
        if not as_json:
            typer.echo(f"  {layout} …", err=True)

    with reported_errors():
        result = run_ground_bench(library, seeds, tuple(only) if only else None, report)
    if as_json:
        typer.echo(json.dumps(result.as_dict(), indent=2))
        return
    typer.echo(f"{result.artifacts} artifacts on {result.pairs} (artifact, layout) pairs, "
               f"{seeds} seed(s): {result.resolved} resolved, {result.refused} refused, "
               f"{result.with_fallback} with a fallback")
    for why, count in result.refusals.items():
        typer.echo(f"  refused {count}x: {why}")
    typer.echo(f"  {result.compared} keypoints against their reference, {result.missed} "
               f"missed (refused); fallback rate {result.fallback_rate}")
    error, normal, step = result.error_mm, result.normal_deg, result.time_ms
    typer.echo(f"  error p50 {error['p50']} mm  p95 {error['p95']} mm  max {error['max']} mm")
    for label, row in result.per_label.items():
        typer.echo(f"    {label:<13} {row['compared']:>4}  p50 {row['p50']} mm  "
                   f"p95 {row['p95']} mm  max {row['max']} mm")
    typer.echo(f"  normal p50 {normal['p50']} deg  p95 {normal['p95']} deg; "
               f"within 10 deg: {result.normals_within_10deg}")
    typer.echo(f"  time per step p50 {step['p50']} ms  p95 {step['p95']} ms")
    for why, count in result.undefined.items():
        typer.echo(f"  no reference {count}x: {why}")
    for name, why in result.not_covered.items():
        typer.echo(f"  not covered: {name} ({why})")
    for name, target in result.targets.items():
        verdict = "met" if target["met"] else "MISSED"
        typer.echo(f"  {name}: {target['measured']} (target {target['target']}): {verdict}")
