"""`msf bench dsl`: how long `msf compile` of a library takes as a fresh process.

A fresh process is what a user waits for, so the figure includes Python's
start-up and every import. An in-process breakdown (warm) says where the time
goes: reading and parsing, checking, building the outputs.
"""

import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

#: The target of the foundation issue: a fresh `msf compile` of the shipped library.
TARGET_S = 0.5


@dataclass(frozen=True)
class DslBenchResult:
    """Wall times [s] of fresh `msf compile` processes, and a breakdown [ms]: Python's
    start-up and the imports (fresh processes), then each step in-process."""

    command: str
    runs: int
    p50_s: float
    p90_s: float
    min_s: float
    max_s: float
    target_s: float
    met: bool
    breakdown_ms: dict[str, float]

    def as_dict(self) -> dict[str, object]:
        """The result as plain data (for `--json`)."""
        return asdict(self)


def _msf_command() -> list[str]:
    script = Path(sys.executable).parent / "msf"
    return [str(script)] if script.exists() else [sys.executable, "-m", "maniskill"]


def _fresh_ms(code: str) -> float:
    """Median wall time [ms] of `python -c code` over 5 fresh processes."""
    times = []
    for _ in range(5):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times)


def _breakdown(sources: list[Path]) -> dict[str, float]:
    from maniskill.dsl.checker import check_sources
    from maniskill.dsl.library_compiler import build_outputs
    from maniskill.dsl.loader import parse_paths
    from maniskill.dsl.parser import load_parser

    interpreter_ms = _fresh_ms("pass")
    imports_ms = _fresh_ms("import maniskill.cli.app, maniskill.dsl.library_compiler")
    clock = time.perf_counter
    load_parser.cache_clear()
    t0 = clock()
    load_parser()
    t1 = clock()
    files, lines = parse_paths(sources)
    t2 = clock()
    library = check_sources(files, lines)
    t3 = clock()
    build_outputs(library)
    t4 = clock()
    grammar_ms, parse_ms, check_ms, build_ms = (
        (b - a) * 1000.0 for a, b in ((t0, t1), (t1, t2), (t2, t3), (t3, t4))
    )
    return {
        "python_startup": round(interpreter_ms, 2),
        "imports": round(imports_ms - interpreter_ms, 2),
        "load_grammar": round(grammar_ms, 2),
        "read_and_parse": round(parse_ms, 2),
        "check": round(check_ms, 2),
        "build_outputs": round(build_ms, 2),
    }


def run_dsl_bench(
    sources: list[Path], runs: int = 20, progress: Callable[[int], None] | None = None
) -> DslBenchResult:
    """Times `runs` fresh `msf compile` processes over `sources`.

    Raises:
        subprocess.CalledProcessError: a compile failed (the sources are invalid).
    """
    command = [*_msf_command(), "compile", *map(str, sources)]
    times: list[float] = []
    with tempfile.TemporaryDirectory(prefix="msf-bench-") as out:
        for i in range(runs):
            start = time.perf_counter()
            subprocess.run([*command, "--out", out], check=True, capture_output=True)
            times.append(time.perf_counter() - start)
            if progress is not None:
                progress(i + 1)
    times.sort()
    p50 = statistics.median(times)
    p90 = times[min(len(times) - 1, round(0.9 * (len(times) - 1)))]
    return DslBenchResult(
        command=" ".join([Path(command[0]).name, *command[1:], "--out", "DIR"]),
        runs=runs,
        p50_s=round(p50, 4),
        p90_s=round(p90, 4),
        min_s=round(times[0], 4),
        max_s=round(times[-1], 4),
        target_s=TARGET_S,
        met=p50 < TARGET_S,
        breakdown_ms=_breakdown(sources),
    )
