"""The skill library a command works with: the sources given, or the defaults."""

from pathlib import Path

from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import LoadedLibrary, load_library


def library_sources(paths: list[Path] | None) -> list[Path]:
    """`paths`, or else the default sources (see `default_sources`)."""
    return list(paths) if paths else default_sources()


def load_skill_library(paths: list[Path] | None) -> LoadedLibrary:
    """The checked library of `paths` (default: `default_sources()`).

    Raises:
        DslDiagnostics: every input, syntax or semantic problem of the sources.
        EmptyLibraryError: the sources define no atomic and no meta skill.
    """
    return load_library(library_sources(paths))
