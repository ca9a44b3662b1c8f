"""Loading a library from paths: discover, read, parse and check every source.

Diagnostics of all files are gathered before anything is raised: input and
syntax errors of every file first (checking names across half-parsed files
would only add noise), otherwise every semantic error of the whole library.
"""

from dataclasses import dataclass
from pathlib import Path

from maniskill.dsl import ast
from maniskill.dsl.checker import check_sources
from maniskill.dsl.diagnostics import Diagnostic, DslDiagnostics
from maniskill.dsl.parser import parse_text
from maniskill.dsl.source_reader import SOURCE_SUFFIXES, discover_sources, read_source
from maniskill.exceptions import DslError
from maniskill.library import SkillLibrary


class EmptyLibraryError(DslError):
    """Sources that define no skill at all: `paths`, the files and folders they came from;
    `bare`, those of them that are folders holding no source file."""

    def __init__(self, paths: list[Path], bare: list[Path]) -> None:
        self.paths = tuple(paths)
        self.bare = tuple(bare)
        suffixes = " or ".join(SOURCE_SUFFIXES)
        shown = [f"{p} (no {suffixes} file)" if p in bare else str(p) for p in paths]
        super().__init__(
            f"no skill defined in {', '.join(shown)}; a library needs at least one skill"
        )


@dataclass(frozen=True)
class LoadedLibrary:
    """The checked library and the parsed files it came from."""

    library: SkillLibrary
    files: tuple[ast.SourceFile, ...]


def parse_paths(paths: list[Path]) -> tuple[tuple[ast.SourceFile, ...], dict[str, list[str]]]:
    """Parses every source under `paths` (see `discover_sources`).

    Returns:
        The parsed files and each file's text split into lines (for diagnostics).

    Raises:
        DslDiagnostics: missing paths, unreadable or malformed files (all of them).
    """
    files: list[ast.SourceFile] = []
    diagnostics: list[Diagnostic] = []
    lines: dict[str, list[str]] = {}
    for path in discover_sources(paths):
        try:
            source = read_source(path)
            lines[source.path] = source.text.split("\n")
            files.append(parse_text(source))
        except DslDiagnostics as exc:
            diagnostics.extend(exc.diagnostics)
            lines.update(exc.source_lines)
    if diagnostics:
        raise DslDiagnostics(diagnostics, lines)
    return tuple(files), lines


def load_library(paths: list[Path]) -> LoadedLibrary:
    """Parses and checks the sources under `paths` into a `SkillLibrary`.

    Raises:
        DslDiagnostics: every input, syntax or semantic problem found.
        EmptyLibraryError: the sources define no atomic and no meta skill.
    """
    files, lines = parse_paths(paths)
    library = check_sources(files, lines)
    if not library.atomic and not library.meta:
        bare = [p for p in paths if p.is_dir() and not discover_sources([p])]
        raise EmptyLibraryError(paths, bare)
    return LoadedLibrary(library, files)
