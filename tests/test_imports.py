"""Every package imports on its own, first, in a fresh interpreter (no import cycles)."""

import subprocess
import sys
from pathlib import Path

import pytest

SUBPACKAGES = sorted(
    f"maniskill.{p.name}"
    for p in (Path(__file__).resolve().parents[1] / "maniskill").iterdir()
    if (p / "__init__.py").is_file()
)
PACKAGES = [*SUBPACKAGES, "maniskill.library", "maniskill.exceptions"]


@pytest.mark.parametrize("package", PACKAGES)
def test_imports_alone(package: str) -> None:
    result = subprocess.run([sys.executable, "-c", f"import {package}"], capture_output=True,
                            text=True)
    assert result.returncode == 0, result.stderr
