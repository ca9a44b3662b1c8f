"""The committed URDF and MJCF are exactly what the generator makes from the YAML files."""

from pathlib import Path

from maniskill.robot.description_builder import build_descriptions, main, write_descriptions


def test_committed_files_equal_a_fresh_generation() -> None:
    for generated in build_descriptions():
        assert generated.up_to_date, (
            f"{generated.path} is stale: run python -m maniskill.robot.description_builder")


def test_generation_is_deterministic() -> None:
    first, second = build_descriptions(), build_descriptions()
    assert [g.text for g in first] == [g.text for g in second]


def test_check_mode_reports_a_stale_file(robot_copy: Path, capsys: object) -> None:
    assert main([str(robot_copy), "--check"]) == 0
    urdf = robot_copy / "r1lite.urdf"
    urdf.write_text(urdf.read_text() + "<!-- edited by hand -->\n")
    assert main([str(robot_copy), "--check"]) == 1
    assert write_descriptions(robot_copy) == (urdf,)
    assert main([str(robot_copy), "--check"]) == 0


def test_a_changed_fact_changes_both_files(robot_copy: Path) -> None:
    facts = robot_copy / "facts.yaml"
    facts.write_text(facts.read_text().replace("upper: 0.4188797075", "upper: 0.4"))
    changed = write_descriptions(robot_copy)
    assert {p.name for p in changed} == {"r1lite.urdf", "r1lite.xml"}
    assert 'upper="0.4"' in (robot_copy / "r1lite.urdf").read_text()
    assert 'range="-1.5533467075 0.4"' in (robot_copy / "r1lite.xml").read_text()


def test_the_generator_imports_neither_engine() -> None:
    folder = Path(__file__).resolve().parents[2] / "maniskill" / "robot"
    for name in ("description_builder.py", "description.py", "urdf_writer.py",
                 "mjcf_writer.py", "robot_spec.py", "facts.py"):
        text = (folder / name).read_text()
        assert "import pinocchio" not in text and "import mujoco" not in text, name
