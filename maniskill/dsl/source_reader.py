"""Reading DSL files safely: size cap, binary and encoding checks before parsing."""

from dataclasses import dataclass
from pathlib import Path

from maniskill.dsl.diagnostics import Diagnostic, DslInputError
from maniskill.dsl.source_pos import SourcePos

#: Sources larger than this are refused before parsing [bytes].
MAX_SOURCE_BYTES = 1_000_000

#: The file suffixes of skill and contract sources.
SOURCE_SUFFIXES = (".skill", ".contract")


@dataclass(frozen=True)
class SourceText:
    """A source file's path (as the user named it) and its decoded text."""

    path: str
    text: str


def _position_of_byte(path: str, data: bytes, offset: int) -> SourcePos:
    line = data.count(b"\n", 0, offset) + 1
    col = offset - (data.rfind(b"\n", 0, offset) + 1) + 1
    return SourcePos(path, line, col, line, col)


def _too_large(path: str, size: int) -> DslInputError:
    return DslInputError(
        [
            Diagnostic(
                SourcePos(path, 1, 1),
                f"file is {size:,} bytes; sources are limited to "
                f"{MAX_SOURCE_BYTES:,} bytes and this one was not parsed",
            )
        ]
    )


def decode_source(path: str, data: bytes) -> SourceText:
    """Checks and decodes the bytes of one source.

    Raises:
        DslInputError: over `MAX_SOURCE_BYTES`, a NUL byte (binary), or not UTF-8;
            the diagnostic points at the offending byte.
    """
    if len(data) > MAX_SOURCE_BYTES:
        raise _too_large(path, len(data))
    nul = data.find(b"\x00")
    if nul >= 0:
        raise DslInputError(
            [
                Diagnostic(
                    _position_of_byte(path, data, nul), "binary file (NUL byte); expected text"
                )
            ]
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DslInputError(
            [
                Diagnostic(
                    _position_of_byte(path, data, exc.start),
                    f"invalid UTF-8 byte 0x{data[exc.start]:02x}; sources must be UTF-8",
                )
            ]
        ) from None
    return SourceText(path, text.removeprefix("\ufeff"))


def read_source(path: Path) -> SourceText:
    """Reads and checks one source file (see `decode_source`).

    Raises:
        DslInputError: unreadable, too large, binary or not UTF-8.
    """
    name = str(path)
    try:
        size = path.stat().st_size
        if size > MAX_SOURCE_BYTES:
            # Refused before reading a huge file into memory.
            raise _too_large(name, size)
        data = path.read_bytes()
    except OSError as exc:
        raise DslInputError(
            [Diagnostic(SourcePos(name, 1, 1), f"cannot read: {exc.strerror or exc}")]
        ) from None
    return decode_source(name, data)


def discover_sources(paths: list[Path]) -> list[Path]:
    """The source files named by `paths`: files as given, folders searched for
    `*.skill` and `*.contract` (recursively, sorted).

    Raises:
        DslInputError: a path that does not exist, or a file with another suffix.
    """
    found: list[Path] = []
    problems: list[Diagnostic] = []
    for path in paths:
        if path.is_dir():
            found.extend(
                sorted(p for p in path.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())
            )
        elif path.is_file():
            if path.suffix not in SOURCE_SUFFIXES:
                problems.append(
                    Diagnostic(
                        SourcePos(str(path), 1, 1),
                        f"not a DSL source: expected a {' or '.join(SOURCE_SUFFIXES)} file",
                    )
                )
            else:
                found.append(path)
        else:
            problems.append(Diagnostic(SourcePos(str(path), 1, 1), "no such file or folder"))
    if problems:
        raise DslInputError(problems)
    unique: dict[str, Path] = {}
    for path in found:
        unique.setdefault(str(path.resolve()), path)
    return list(unique.values())
