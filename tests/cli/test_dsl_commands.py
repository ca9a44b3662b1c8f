"""`msf compile`, `check`, `fmt`, `skills` and `bench dsl` through typer's CliRunner."""

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from maniskill.cli.app import app
from maniskill.resources import data_dir

runner = CliRunner()


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A folder holding a copy of the shipped skills/ and contracts/, as the cwd."""
    shutil.copytree(data_dir("skills"), tmp_path / "skills")
    shutil.copytree(data_dir("contracts"), tmp_path / "contracts")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_compile_writes_the_library_and_schemas(project: Path) -> None:
    result = runner.invoke(app, ["compile"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].startswith("compiled 5 atomic and 7 meta skills from 13 files (sha256:")
    assert lines[1:] == [
        "  wrote build/skill_library.yaml",
        "  wrote build/schemas/SkillLibrary.schema.json",
        "  wrote build/schemas/FilledSkill.schema.json",
    ]
    assert (
        (project / "build/skill_library.yaml")
        .read_text()
        .startswith("apiVersion: maniskill/v1\nkind: SkillLibrary\n")
    )
    json.loads((project / "build/schemas/FilledSkill.schema.json").read_text())


def test_compile_to_another_folder(project: Path) -> None:
    result = runner.invoke(app, ["compile", "skills", "contracts", "--out", "out/lib"])
    assert result.exit_code == 0, result.output
    assert (project / "out/lib/skill_library.yaml").is_file()


def test_compile_error_prints_positions_and_carets_and_writes_nothing(project: Path) -> None:
    meta = project / "skills/meta.skill"
    meta.write_text(meta.read_text().replace("Grasp(held) -> MoveTo(held, @lift)", "Grap(held)"))
    grasp = project / "skills/grasp.skill"
    grasp.write_text(grasp.read_text().replace("tolerance: precise", "tolerance: precis"))
    result = runner.invoke(app, ["compile"])
    assert result.exit_code == 1
    assert result.stdout == ""
    assert result.stderr == (
        "skills/grasp.skill:37:16: error: unknown tolerance class 'precis' (did you mean "
        "'precise'?); known: loose, moderate, precise\n"
        "        tolerance: precis\n"
        "                   ^\n"
        "skills/meta.skill:8:25: error: unknown skill 'Grap' (did you mean 'Grasp'?); known: "
        "Fold, Grasp, MoveTo, Pick, Place, Pour, Press, PutDown, Release, Rotate, Stack, Unscrew\n"
        "    meta skill Pick(held) = Grap(held)\n"
        "                            ^\n"
        "2 errors\n"
    )
    assert not (project / "build").exists()


def test_compile_error_keeps_an_earlier_build(project: Path) -> None:
    assert runner.invoke(app, ["compile"]).exit_code == 0
    before = (project / "build/skill_library.yaml").read_bytes()
    (project / "skills/broken.skill").write_text("atomic skill X( {\n")
    result = runner.invoke(app, ["compile"])
    assert result.exit_code == 1
    assert result.stderr.startswith(
        "skills/broken.skill:1:17: error: unexpected '{'; expected one of ')', a name\n"
    )
    assert (project / "build/skill_library.yaml").read_bytes() == before


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"ab\x00", "skills/bad.skill:1:3: error: binary file (NUL byte); expected text"),
        (
            b"# caf\xe9\n",
            "skills/bad.skill:1:6: error: invalid UTF-8 byte 0xe9; sources must be UTF-8",
        ),
    ],
)
def test_binary_and_non_utf8_files_are_refused(project: Path, content: bytes, message: str) -> None:
    (project / "skills/bad.skill").write_bytes(content)
    result = runner.invoke(app, ["compile"])
    assert result.exit_code == 1
    assert result.stderr.splitlines()[0] == message
    assert "Traceback" not in result.output


def test_missing_path_and_wrong_suffix(project: Path) -> None:
    # A missing path is said plainly (a usage error, exit 1), not as `nowhere:1:1: error:`.
    result = runner.invoke(app, ["check", "nowhere"])
    assert result.exit_code == 1
    assert result.stderr.endswith("Error: Invalid value for 'paths': path 'nowhere' does not "
                                  "exist.\n")
    (project / "notes.txt").write_text("hello")
    result = runner.invoke(app, ["check", "notes.txt"])
    assert result.exit_code == 1
    assert result.stderr == (
        "notes.txt:1:1: error: not a DSL source: expected a .skill or .contract file\n"
        "1 error\n"
    )


def test_check_reports_and_writes_nothing(project: Path) -> None:
    result = runner.invoke(app, ["check"])
    assert result.exit_code == 0
    assert result.stdout.startswith(
        "ok: 5 atomic skills, 7 meta skills, 9 predicates in 13 files (sha256:"
    )
    assert not (project / "build").exists()


def test_empty_file_is_accepted(project: Path) -> None:
    (project / "skills/empty.skill").write_text("")
    assert runner.invoke(app, ["check"]).exit_code == 0


def test_fmt_check_diff_and_rewrite(project: Path) -> None:
    release = project / "skills/release.skill"
    canonical = release.read_text()
    release.write_text(canonical.replace("  contact: terminate", "  contact :   terminate"))
    check = runner.invoke(app, ["fmt", "--check"])
    assert check.exit_code == 1
    assert (
        check.stderr
        == "would reformat skills/release.skill\n1 would change, 12 already formatted\n"
    )
    diff = runner.invoke(app, ["fmt", "--diff", "skills/release.skill"])
    assert diff.exit_code == 0
    assert "-  contact :   terminate\n+  contact: terminate\n" in diff.stdout
    assert release.read_text() != canonical
    rewrite = runner.invoke(app, ["fmt"])
    assert rewrite.exit_code == 0
    assert rewrite.stdout == "reformatted skills/release.skill\n1 reformatted, 12 unchanged\n"
    assert release.read_text() == canonical
    assert runner.invoke(app, ["fmt", "--check"]).exit_code == 0


def test_fmt_refuses_files_with_syntax_errors(project: Path) -> None:
    release = project / "skills/release.skill"
    release.write_text(release.read_text() + "stage {\n")
    before = release.read_text()
    result = runner.invoke(app, ["fmt"])
    assert result.exit_code == 1
    assert result.stderr.startswith("skills/release.skill:26:1: error: unexpected 'stage'")
    assert release.read_text() == before


def test_skills_text_and_json(project: Path) -> None:
    text = runner.invoke(app, ["skills"])
    assert text.exit_code == 0
    assert (
        "  Pour(held, target) = Grasp(held, @lift) -> MoveTo(held, @above target) -> "
        "Rotate(held, @tilt target)\n" in text.stdout
    )
    assert (
        "      expands to: Grasp(held, @lift) -> MoveTo(held, @lift) -> MoveTo(held, @above "
        "target) -> Release(held)\n" in text.stdout
    )
    data = json.loads(runner.invoke(app, ["skills", "--json"]).stdout)
    assert [s["name"] for s in data["atomic"]] == ["Grasp", "MoveTo", "Press", "Release", "Rotate"]
    pick = next(m for m in data["meta"] if m["name"] == "Pick")
    assert pick == {
        "name": "Pick",
        "roles": ["held"],
        "rule": ["Grasp(held, @lift)", "MoveTo(held, @lift)"],
        "atomic": ["Grasp(held, @lift)", "MoveTo(held, @lift)"],
        "verbs": ["pick", "pick up", "grab", "take", "lift"],
        "arms": "single",
    }


def test_default_sources_fall_back_to_the_shipped_library(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["check"])
    assert result.exit_code == 0
    assert "13 files" in result.stdout


def test_bench_dsl_json(project: Path) -> None:
    result = runner.invoke(app, ["bench", "dsl", "--runs", "2", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["runs"] == 2
    assert data["command"] == "msf compile skills contracts --out DIR"
    assert data["min_s"] <= data["p50_s"] <= data["max_s"]
    assert set(data["breakdown_ms"]) == {
        "python_startup",
        "imports",
        "load_grammar",
        "read_and_parse",
        "check",
        "build_outputs",
    }


@pytest.mark.parametrize(
    "command",
    [
        [],
        ["compile"],
        ["check"],
        ["fmt"],
        ["skills"],
        ["plan"],
        ["fill"],
        ["diff"],
        ["scene"],
        ["scene", "list"],
        ["scene", "show"],
        ["bench"],
        ["bench", "dsl"],
    ],
)
def test_every_command_has_help(command: list[str]) -> None:
    result = runner.invoke(app, [*command, "--help"])
    assert result.exit_code == 0
    assert "Usage: msf" in result.stdout


def test_plan_text_json_and_error() -> None:
    text = runner.invoke(app, ["plan", "pick the cup and place it into the box"])
    assert text.exit_code == 0
    assert text.stdout.splitlines()[:3] == [
        "calls (2):",
        "   0  Pick(held=cup)",
        "   1  Place(held=cup, target=box)",
    ]
    data = json.loads(runner.invoke(app, ["plan", "press the button", "--json"]).stdout)
    assert data["calls"] == [{"skill": "Press", "held": None, "target": "button", "hints": []}]
    bad = runner.invoke(app, ["plan", "pick the cup, then grap it"])
    assert bad.exit_code == 1
    assert bad.stderr.splitlines()[1:] == [
        "    pick the cup, then grap it",
        "                       ^^^^",
    ]
    assert bad.stderr.startswith("error: column 20: unknown verb 'grap' (did you mean 'grasp'?)")


def test_fill_then_diff_joint_and_independent_generation(project: Path) -> None:
    joint = runner.invoke(app, ["fill", "Grasp", "black cup", "--in", "Pour", "--json"])
    assert joint.exit_code == 0, joint.output
    joint_path = json.loads(joint.stdout)["path"]
    assert json.loads(joint.stdout) == {
        "path": joint_path,
        "cache": "miss",
        "tokens": {"contract": 0, "skill": 0},
    }
    assert joint_path.startswith("skills/filled/Grasp/black-cup--")
    again = runner.invoke(app, ["fill", "Grasp", "black cup", "--in", "Pour"])
    assert again.stdout == f"{joint_path} (cache hit, 0 tokens)\n"
    alone = runner.invoke(
        app, ["fill", "Grasp", "black cup", "--in", "Pour", "--ablation", "a2", "--json"]
    )
    alone_path = json.loads(alone.stdout)["path"]
    diff = runner.invoke(app, ["diff", alone_path, joint_path])
    assert diff.exit_code == 0
    lines = diff.stdout.splitlines()
    assert lines[0] == "metadata.ablation: a2 → none"
    assert "spec.contract.normal.constraint: upright → range" in lines
    assert "+ spec.contract.normal.range_deg: [25.0, 35.0]" in lines
    same = runner.invoke(app, ["diff", joint_path, joint_path])
    assert same.stdout == "no differences\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["fill", "Grap", "cup"],
            "error: unknown skill 'Grap' (did you mean 'Grasp'?); known: "
            "Grasp, MoveTo, Press, Release, Rotate\n",
        ),
        (
            ["fill", "Grasp", "cup", "--kappa", "colour=red"],
            "error: bad kappa part 'colour=red': write key=value with keys rigidity, size, shape\n",
        ),
        (["diff", "a.yaml", "b.yaml"], "error: a.yaml: file does not exist\n"),
    ],
)
def test_fill_and_diff_errors(project: Path, args: list[str], message: str) -> None:
    before = sorted(project.rglob("*"))
    result = runner.invoke(app, args)
    assert result.exit_code == 1
    assert result.stderr == message
    assert sorted(project.rglob("*")) == before
