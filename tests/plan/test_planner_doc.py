"""docs/planner.md: its transcripts are what `msf plan` prints, and it covers every form."""

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app

DOC = (Path(__file__).resolve().parents[2] / "docs/planner.md").read_text(encoding="utf-8")
TRANSCRIPTS = re.findall(r"```console\n\$ (msf plan .*?)\n(.*?)```", DOC, re.S)


@pytest.mark.parametrize(("command", "expected"), TRANSCRIPTS, ids=lambda c: str(c)[:40])
def test_transcript_is_what_msf_plan_prints(command: str, expected: str) -> None:
    result = CliRunner().invoke(app, shlex.split(command)[1:])
    assert result.stdout + result.stderr == expected


def test_doc_has_its_four_transcripts() -> None:
    # Two of reading instructions, two of plans checked against what the robot holds.
    assert len(TRANSCRIPTS) == 4
