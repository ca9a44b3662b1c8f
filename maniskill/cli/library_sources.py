"""The skill library a command works with: the sources given (or the defaults), loaded and
checked, and refused when they define no skill.

The refusal belongs with loading (`maniskill.dsl.loader.load_library`); it is here until
that module can take it, so that every command that loads a library refuses an empty one.
"""

from pathlib import Path

from maniskill.dsl.library_compiler import default_sources
from maniskill.dsl.loader import LoadedLibrary, load_library
from maniskill.dsl.source_reader import SOURCE_SUFFIXES, discover_sources
from maniskill.exceptions import DslError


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


def library_sources(paths: list[Path] | None) -> list[Path]:
    """`paths`, or else the default sources (see `default_sources`)."""
    return list(paths) if paths else default_sources()


def load_skill_library(paths: list[Path] | None) -> LoadedLibrary:
    """The checked library of `paths` (default: `default_sources()`).

    Raises:
        DslDiagnostics: every input, syntax or semantic problem of the sources.
        EmptyLibraryError: the sources define no atomic and no meta skill.
    """
    sources = library_sources(paths)
    loaded = load_library(sources)
    if not loaded.library.atomic and not loaded.library.meta:
        bare = [p for p in sources if p.is_dir() and not discover_sources([p])]
        raise EmptyLibraryError(sources, bare)
    return loaded
