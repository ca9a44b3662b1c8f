"""`msf run --viewer`: MuJoCo's viewer on a virtual X display (Xvfb), and the clear refusal
where there is no display at all."""

import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

DEFAULT = "pick the red lego and place it into the black cup"
MSF = Path(sys.executable).parent / "msf"


@pytest.fixture
def virtual_display() -> Iterator[str]:
    """A fresh Xvfb server; its display name (":N")."""
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (scripts/install.sh installs it)")
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24",
                               "-nolisten", "tcp"], pass_fds=(write,),
                              stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as announced:
        number = announced.readline().strip()
    try:
        yield f":{number}"
    finally:
        server.terminate()
        server.wait(10)


def test_a_run_is_shown_in_the_viewer_at_real_time(virtual_display: str, artifacts: Path,
                                                   tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    env["DISPLAY"] = virtual_display
    trace = tmp_path / "trace.json"
    result = subprocess.run([str(MSF), "run", DEFAULT, "--viewer", "--artifacts",
                             str(artifacts), "--trace", str(trace)], env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "X Error" not in result.stderr
    assert "succeeded" in result.stdout
    # Paced to the wall clock: never faster than real time.
    factor = float(result.stdout.rsplit("(", 1)[1].split("x real time")[0])
    assert factor <= 1.05


def test_without_a_display_the_viewer_is_refused_before_running(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = CliRunner().invoke(app, ["run", DEFAULT, "--viewer"])
    assert result.exit_code == 1
    assert ("error: --viewer needs a display and neither DISPLAY nor WAYLAND_DISPLAY is set; "
            "record the run with --record run.mp4 instead") in result.output
