"""The skill-library DSL: reading, parsing, checking and formatting skill and contract sources.

Loading a whole library (`maniskill.dsl.loader.load_library`) and compiling it
(`maniskill.dsl.library_compiler`) live in their modules: they build
`maniskill.library`, which itself uses this package's positions.
"""

from maniskill.dsl.diagnostics import Diagnostic, DslDiagnostics, DslInputError, DslSyntaxError
from maniskill.dsl.formatter import format_file
from maniskill.dsl.parser import parse_file, parse_text
from maniskill.dsl.source_pos import SourcePos

__all__ = [
    "Diagnostic",
    "DslDiagnostics",
    "DslInputError",
    "DslSyntaxError",
    "SourcePos",
    "format_file",
    "parse_file",
    "parse_text",
]
