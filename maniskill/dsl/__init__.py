"""The skill-library DSL: reading, parsing, checking and formatting skill and contract sources."""

from maniskill.dsl.diagnostics import Diagnostic, DslDiagnostics, DslInputError, DslSyntaxError
from maniskill.dsl.formatter import format_file
from maniskill.dsl.library_compiler import compile_library, default_sources
from maniskill.dsl.loader import LoadedLibrary, load_library, parse_paths
from maniskill.dsl.parser import parse_file, parse_text

__all__ = [
    "Diagnostic",
    "DslDiagnostics",
    "DslInputError",
    "DslSyntaxError",
    "LoadedLibrary",
    "compile_library",
    "default_sources",
    "format_file",
    "load_library",
    "parse_file",
    "parse_paths",
    "parse_text",
]
