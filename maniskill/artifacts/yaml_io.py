"""Deterministic YAML, and the one way msf reads a YAML file.

Writing: the same data always gives the same bytes. Keys keep the order the data was
built in (artifacts build theirs in a fixed order), no anchors or aliases, block style,
UTF-8, no line wrapping.

Reading (`read_yaml`): artifacts, grounded programs, scenes, robot files and suites are
read as strictly as DSL sources: a size cap, no NUL byte, UTF-8 only, and a key that
appears twice in a mapping is refused (plain YAML would keep the last one silently).
"""

from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from maniskill.exceptions import ArtifactError, ManiskillError

#: YAML files larger than this are refused before reading [bytes].
MAX_YAML_BYTES = 1_000_000

_Dumper: type[yaml.SafeDumper] = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_MERGE_TAG = "tag:yaml.org,2002:merge"


class _NoAliasDumper(_Dumper):  # type: ignore[misc, valid-type]
    def ignore_aliases(self, data: Any) -> bool:
        return True


class _UniqueKeyLoader(_Loader):  # type: ignore[misc, valid-type]
    """The safe loader, refusing a mapping that has a key twice."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        first: dict[Any, yaml.Mark] = {}
        for key_node, _ in node.value:
            if key_node.tag == _MERGE_TAG:
                continue  # `<<: *base` merges on purpose
            key = self.construct_object(key_node, deep=True)
            try:
                earlier = first.get(key)
            except TypeError:
                continue  # an unhashable key: the safe loader reports it
            if earlier is not None:
                raise yaml.constructor.ConstructorError(
                    None,
                    None,
                    f"key {key!r} appears twice in a mapping (first at line {earlier.line + 1})",
                    key_node.start_mark,
                )
            first[key] = key_node.start_mark
        mapping: dict[Any, Any] = super().construct_mapping(node, deep)
        return mapping


class ArtifactFileError(ArtifactError):
    """An artifact file that cannot be read as YAML: the file (as given) and the problem."""

    def __init__(self, path: Path, problem: str) -> None:
        self.path = path
        self.problem = problem
        super().__init__(f"{path}: {problem}")


def dump_yaml(data: Any) -> str:
    """`data` as deterministic block-style YAML text."""
    return yaml.dump(
        data,
        Dumper=_NoAliasDumper,
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=False,
        width=10_000,
    )


def load_yaml(text: str) -> Any:
    """Parses YAML text safely (no Python objects; a key twice in a mapping is refused).

    Raises:
        yaml.YAMLError: the text is not YAML, or a mapping has a key twice.
    """
    return yaml.load(text, Loader=_UniqueKeyLoader)


def _line_col(data: bytes, offset: int) -> str:
    line = data.count(b"\n", 0, offset) + 1
    col = offset - (data.rfind(b"\n", 0, offset) + 1) + 1
    return f"line {line}, column {col}"


class _Unreadable(Exception):
    """Why a file's text could not be had (the message is the problem)."""


def _read_text(path: Path) -> str:
    """The checked text of the file at `path`.

    Raises:
        _Unreadable: missing, unreadable, too large, binary or not UTF-8.
    """
    try:
        size = path.stat().st_size
        if size > MAX_YAML_BYTES:
            # Refused before reading a huge file into memory.
            raise _Unreadable(
                f"file is {size:,} bytes; YAML files are limited to {MAX_YAML_BYTES:,} "
                "bytes and this one was not read"
            )
        data = path.read_bytes()
    except FileNotFoundError:
        raise _Unreadable("file does not exist") from None
    except IsADirectoryError:
        raise _Unreadable("is a folder, not a file") from None
    except OSError as error:
        raise _Unreadable(f"cannot read: {error.strerror or error}") from None
    nul = data.find(b"\x00")
    if nul >= 0:
        raise _Unreadable(f"binary file (NUL byte at {_line_col(data, nul)}); expected YAML text")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise _Unreadable(
            f"invalid UTF-8 byte 0x{data[error.start]:02x} at {_line_col(data, error.start)}; "
            "YAML files must be UTF-8"
        ) from None


def _not_yaml(error: yaml.YAMLError) -> str:
    mark = getattr(error, "problem_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = getattr(error, "problem", None)
    return f"not valid YAML{where}" + (f": {problem}" if problem else "")


def read_yaml(
    path: Path, error_type: Callable[[Path, str], ManiskillError] = ArtifactFileError
) -> Any:
    """Reads, checks and parses one YAML file: the one reader of every YAML file msf takes.

    Args:
        error_type: builds the error raised from the file and the problem (a stage's own
            file error; default `ArtifactFileError`).

    Raises:
        the error type: the file does not exist or cannot be read, is larger than
            `MAX_YAML_BYTES`, binary, not UTF-8 or not YAML, or a mapping has a key twice
            (the problem says where: line and column).
    """
    try:
        return load_yaml(_read_text(path))
    except _Unreadable as error:
        raise error_type(path, str(error)) from None
    except yaml.YAMLError as error:
        raise error_type(path, _not_yaml(error)) from None
