"""The one entry point that parses DSL text, and the only place Lark errors are seen.

`parse_source` returns a `SourceFile` or raises `DslSyntaxError` listing every
syntax error of the file: after an error it resumes at the next line that
starts a declaration, so one typo does not hide the next.
"""

import re
import threading
from functools import cache
from pathlib import Path

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from maniskill.dsl import ast
from maniskill.dsl.diagnostics import Diagnostic, DslSyntaxError
from maniskill.dsl.source_pos import SourcePos
from maniskill.dsl.source_reader import SourceText, read_source
from maniskill.dsl.tree_builder import TreeBuilder
from maniskill.resources import data_dir

#: Lines that start a declaration: where parsing resumes after a syntax error.
_DECLARATION_START = re.compile(
    r"^(predicate|offset\s+class|tolerance\s+class|atomic\s+skill|meta\s+skill|contract)\b",
    re.MULTILINE,
)

#: At most this many syntax errors are reported per file.
MAX_SYNTAX_ERRORS = 20

_TERMINAL_NAMES = {
    "NAME": "a name",
    "NUMBER": "a number",
    "STRING": 'a "quoted string"',
    "HOLE": "'?'",
    "NOT": "'not'",
    "$END": "end of file",
}


class _CommentSink:
    """Collects the COMMENT tokens Lark's lexer skips, for one parse at a time."""

    def __init__(self) -> None:
        self.tokens: list[Token] = []
        self.lock = threading.Lock()

    def __call__(self, token: Token) -> Token:
        self.tokens.append(token)
        return token


_comments = _CommentSink()


@cache
def load_parser() -> Lark:
    """The LALR parser of `grammar/skill_library.lark`, built once per process."""
    grammar = (data_dir("grammar") / "skill_library.lark").read_text(encoding="utf-8")
    return Lark(
        grammar,
        parser="lalr",
        propagate_positions=True,
        maybe_placeholders=True,
        lexer_callbacks={"COMMENT": _comments},
    )


def _describe_terminal(name: str) -> str:
    if name in _TERMINAL_NAMES:
        return _TERMINAL_NAMES[name]
    try:
        pattern = load_parser().get_terminal(name).pattern
    except KeyError:
        return name
    return f"'{pattern.value}'"


def _expected(names: set[str] | frozenset[str]) -> str:
    described = sorted({_describe_terminal(n) for n in names})
    if not described:
        return ""
    if len(described) == 1:
        return f"; expected {described[0]}"
    return "; expected one of " + ", ".join(described)


def _end_of(text: str) -> tuple[int, int]:
    """(line, column) just after the last character of `text`."""
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1


def _diagnostic(path: str, text: str, error: UnexpectedInput) -> Diagnostic:
    at_end = isinstance(error, UnexpectedEOF) or (
        isinstance(error, UnexpectedToken) and error.token.type == "$END"
    )
    if at_end:
        line, col = _end_of(text)
    else:
        line = max(error.line, 1) if isinstance(error.line, int) else 1
        col = max(error.column, 1) if isinstance(error.column, int) else 1
    pos = SourcePos(path, line, col, line, col + 1)
    if isinstance(error, UnexpectedCharacters):
        message = f"unexpected character {error.char!r}{_expected(error.allowed or set())}"
    elif isinstance(error, UnexpectedEOF):
        message = f"unexpected end of file{_expected(set(error.expected))}"
    elif isinstance(error, UnexpectedToken):
        token = error.token
        if token.type == "$END":
            message = f"unexpected end of file{_expected(error.expected)}"
        else:
            message = f"unexpected {token.value!r}{_expected(error.expected)}"
    else:
        message = str(error)
    return Diagnostic(pos, message)


def _offset_of(text: str, line: int, col: int) -> int:
    lines = text.split("\n")
    return sum(len(x) + 1 for x in lines[: line - 1]) + col - 1


def _blank(text: str, end: int) -> str:
    """`text` with everything before `end` turned into spaces (newlines kept)."""
    head = re.sub(r"[^\n]", " ", text[:end])
    return head + text[end:]


def _resume_point(text: str, error_offset: int) -> int | None:
    """The offset of the first declaration start after the error's line."""
    line_end = text.find("\n", error_offset)
    if line_end < 0:
        return None
    match = _DECLARATION_START.search(text, line_end + 1)
    return match.start() if match else None


def parse_text(source: SourceText) -> ast.SourceFile:
    """Parses one decoded source into its syntax tree.

    Raises:
        DslSyntaxError: every syntax error of the file (up to `MAX_SYNTAX_ERRORS`).
    """
    parser = load_parser()
    text = source.text
    diagnostics: list[Diagnostic] = []
    with _comments.lock:
        while True:
            _comments.tokens = []
            try:
                tree = parser.parse(text)
            except UnexpectedInput as error:
                diagnostic = _diagnostic(source.path, text, error)
                diagnostics.append(diagnostic)
                offset = _offset_of(text, diagnostic.pos.line, diagnostic.pos.col)
                resume = _resume_point(text, offset)
                if resume is None or len(diagnostics) >= MAX_SYNTAX_ERRORS:
                    break
                text = _blank(text, resume)
                continue
            comment_tokens = list(_comments.tokens)
            break
    if diagnostics:
        raise DslSyntaxError(diagnostics, {source.path: source.text.split("\n")}) from None
    declarations = TreeBuilder(source.path).transform(tree)
    comments = tuple(
        ast.Comment(
            str(t).rstrip(),  # trailing blanks are layout, not part of what it says
            pos=SourcePos(
                source.path, t.line or 1, t.column or 1, t.end_line or 1, t.end_column or 1
            ),
        )
        for t in comment_tokens
    )
    return ast.SourceFile(source.path, tuple(declarations), comments)


def parse_file(path: Path) -> ast.SourceFile:
    """Reads, checks and parses one file.

    Raises:
        DslInputError: unreadable, too large, binary or not UTF-8.
        DslSyntaxError: the text does not follow the grammar.
    """
    return parse_text(read_source(path))
