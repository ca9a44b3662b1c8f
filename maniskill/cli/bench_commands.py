"""`msf bench ...`: the benchmarks, with their figures."""

import json
from pathlib import Path
from typing import Annotated

import typer

from maniskill.cli.reporting import reported_errors

bench_app = typer.Typer(
    help="Benchmarks with the figures quoted in docs/ (run them on your machine).",
    no_args_is_help=True,
)


@bench_app.command("dsl")
def bench_dsl(
    paths: Annotated[
        list[Path] | None,
        typer.Argument(help="Sources to compile (default: as `msf compile`).", show_default=False),
    ] = None,
    runs: Annotated[int, typer.Option("--runs", min=1, max=1000, help="Fresh processes.")] = 20,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """Time `msf compile` as a fresh process (target: p50 under 0.5 s)."""
    import subprocess

    from maniskill.bench.dsl_bench import run_dsl_bench
    from maniskill.dsl.library_compiler import default_sources
    from maniskill.dsl.loader import load_library

    sources = list(paths) if paths else default_sources()
    with reported_errors():
        load_library(sources)  # bad sources: a clear error here, not a failed subprocess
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
