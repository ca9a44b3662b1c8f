"""The README's two commands, the CI script that runs one of them, and its transcripts."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")
MSF = Path(sys.executable).parent / "msf"


def marked_block(name: str) -> list[str]:
    match = re.search(rf"<!-- ci:{name} -->\n```bash\n(.*?)```\n<!-- /ci:{name} -->", README, re.S)
    assert match, f"README has no ci:{name} block"
    return match.group(1).strip().splitlines()


def console_blocks() -> list[tuple[str, str]]:
    """(command, output) of each ```console block."""
    blocks = re.findall(r"```console\n\$ (.*?)\n(.*?)```", README, re.S)
    return [(command, output) for command, output in blocks]


def test_readme_has_exactly_two_commands_for_a_fresh_machine() -> None:
    assert marked_block("main") == [
        'bash scripts/install.sh && .venv/bin/msf run "pick the red lego and place it into the '
        'black cup"'
    ]
    assert marked_block("test") == [
        "bash scripts/install.sh && .venv/bin/python -m pytest -q -n auto --dist loadfile"]
    assert README.count("```bash") == 2


def test_ci_runs_the_readmes_test_command() -> None:
    script = (ROOT / ".ci/run").read_text()
    extract = re.search(r"cmd=\$\((awk .*?README\.md)\)", script)
    assert extract, ".ci/run must read its command from README.md"
    command = subprocess.run(
        ["bash", "-c", extract.group(1)], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()
    assert command == marked_block("test")[0]
    assert 'bash -c "$cmd"' in script


def test_install_script_installs_the_system_libraries_and_the_package() -> None:
    script = (ROOT / "scripts/install.sh").read_text()
    for package in ["libusb-1.0-0", "libosmesa6", "libegl1", "libgl1-mesa-dri", "libgomp1"]:
        assert package in script
    assert 'pip install -q -e ".[dev]"' in script


def run_transcript(command: str, cwd: Path) -> str:
    args = command.split()
    assert args[0] == ".venv/bin/msf"
    result = subprocess.run([str(MSF), *args[1:]], cwd=cwd, capture_output=True, text=True)
    return result.stdout + result.stderr


def test_readme_compile_transcript_is_what_msf_prints(tmp_path: Path) -> None:
    shutil.copytree(ROOT / "skills", tmp_path / "skills")
    shutil.copytree(ROOT / "contracts", tmp_path / "contracts")
    (command, expected), _ = console_blocks()
    assert run_transcript(command, tmp_path) == expected


def test_readme_error_transcript_is_what_msf_prints() -> None:
    _, (command, expected) = console_blocks()
    assert run_transcript(command, ROOT) == expected
    assert not (ROOT / "examples/dsl/build").exists()
