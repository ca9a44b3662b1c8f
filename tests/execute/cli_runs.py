"""`msf run` through the CLI, its trace read back: what the end-to-end tests drive."""

import json
import os
from pathlib import Path
from typing import Any

from typer.testing import CliRunner

from maniskill.cli.app import app

runner = CliRunner()


def traced_run(tmp_path: Path, *args: str) -> tuple[int, dict[str, Any]]:
    """`msf run ARGS` with the test session's artifacts (conftest's MSF_TEST_ARTIFACTS): its
    exit code and its trace."""
    code, trace, _ = traced_run_with_output(tmp_path, *args)
    return code, trace


def traced_run_with_output(tmp_path: Path, *args: str) -> tuple[int, dict[str, Any], str]:
    """`traced_run`, and what the command printed."""
    trace = tmp_path / "trace.json"
    cache = ["--artifacts", os.environ["MSF_TEST_ARTIFACTS"]]
    result = runner.invoke(app, ["run", *args, *cache, "--trace", str(trace)])
    assert trace.is_file(), result.output
    return result.exit_code, json.loads(trace.read_text()), result.output
