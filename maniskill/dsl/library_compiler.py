"""`msf compile`: DSL sources to the SkillLibrary artifact and the JSON Schemas.

Everything is built in memory first and written only when the whole library
is valid, each file atomically, so a bad source never leaves a partial build.
"""

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from maniskill.artifacts.atomic_write import write_files_atomic
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.artifacts.skill_library_document import library_document, schema_hash
from maniskill.artifacts.yaml_io import dump_yaml
from maniskill.dsl.loader import load_library
from maniskill.dsl.source_reader import SOURCE_SUFFIXES
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir

#: Where the static schemas live in the package.
_SCHEMA_DIR = Path(__file__).resolve().parent.parent / "artifacts" / "schemas"

LIBRARY_FILE = "skill_library.yaml"


@dataclass(frozen=True)
class CompiledLibrary:
    """What `compile_library` produced: the library, its hash and the files."""

    library: SkillLibrary
    schema_hash: str
    files: tuple[Path, ...]


def default_sources(cwd: Path | None = None) -> list[Path]:
    """`skills/` and `contracts/` of the current folder (those holding sources), or
    else the library shipped with msf."""
    here = cwd or Path.cwd()
    local = [
        name
        for name in ("skills", "contracts")
        if (here / name).is_dir()
        and any(p.suffix in SOURCE_SUFFIXES for p in (here / name).rglob("*"))
    ]
    if local:
        return [Path(n) if cwd is None else here / n for n in local]
    return [data_dir("skills"), data_dir("contracts")]


def _json(data: Any) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def build_outputs(library: SkillLibrary) -> dict[str, str]:
    """The text of every output file, by path relative to the output folder."""
    document = library_document(library)
    return {
        LIBRARY_FILE: dump_yaml(document),
        "schemas/SkillLibrary.schema.json": (_SCHEMA_DIR / "SkillLibrary.schema.json").read_text(
            encoding="utf-8"
        ),
        "schemas/FilledSkill.schema.json": _json(filled_skill_schema(library)),
    }


def compile_library(paths: list[Path], out_dir: Path) -> CompiledLibrary:
    """Checks the sources under `paths` and writes the library and schemas to `out_dir`.

    Raises:
        DslDiagnostics: any input, syntax or semantic problem (nothing is written).
        OSError: `out_dir` cannot be written.
    """
    loaded = load_library(paths)
    outputs = build_outputs(loaded.library)
    written = write_files_atomic(out_dir, outputs)
    return CompiledLibrary(loaded.library, schema_hash(loaded.library), tuple(written))
