"""An evaluation's results as JSON Lines, a file to commit: a first line
`{"provenance": {...}}` (what made the results database), then one trial a line
(`TrialResult.as_dict()`, keys sorted) in key order, so the same results give the same bytes.

`read_jsonl` reads such a file back, checking every field, so that a committed export can
be reported on again without the database.
"""

import json
import types
import typing
from collections.abc import Iterable, Mapping
from dataclasses import fields
from pathlib import Path
from typing import Any

from maniskill.artifacts.atomic_write import write_atomic
from maniskill.eval.results_db import ResultsDatabase
from maniskill.eval.trial_result import TrialResult
from maniskill.exceptions import ManiskillError

_PROVENANCE = "provenance"


class ExportFileError(ManiskillError):
    """A JSON Lines export that cannot be read: the file, the line (0: the whole file) and
    the problem."""

    def __init__(self, path: Path, line: int, problem: str) -> None:
        self.path = path
        self.line = line
        self.problem = problem
        super().__init__(f"{path}: {f'line {line}: ' if line else ''}{problem}")


def _line(data: Mapping[str, Any]) -> str:
    # No NaN or infinity: they are not JSON, and other readers would refuse the file.
    return json.dumps(data, sort_keys=True, allow_nan=False, ensure_ascii=False)


def export_jsonl(results: Iterable[TrialResult], path: Path,
                 provenance: Mapping[str, str]) -> int:
    """Writes `provenance` and `results` (in key order) to `path` as JSON Lines, atomically
    (see the module docstring); returns how many trials it wrote.

    Raises:
        OSError: `path` cannot be written.
    """
    ordered = sorted(results, key=lambda r: r.key)
    lines = [_line({_PROVENANCE: dict(sorted(provenance.items()))}),
             *(_line(r.as_dict()) for r in ordered)]
    write_atomic(path, "".join(f"{line}\n" for line in lines))
    return len(ordered)


def export_folder(folder: Path, path: Path) -> int:
    """Exports the results database of `folder` to `path` (see `export_jsonl`); returns how
    many trials it wrote.

    Raises:
        ResultsFolderError: `folder` holds no results database of msf eval.
        OSError: `path` cannot be written.
    """
    database = ResultsDatabase.open(folder)
    try:
        return export_jsonl(list(database.results()), path, database.provenance())
    finally:
        database.close()


def _fits(value: Any, annotation: Any) -> bool:
    """Whether a JSON value is one of a `TrialResult` field's type."""
    if annotation is bool:
        return isinstance(value, bool)
    if annotation in (int, float):
        # JSON has one number type: a bool is not one, an int is a float's value too.
        allowed = (int,) if annotation is int else (int, float)
        return isinstance(value, allowed) and not isinstance(value, bool)
    if annotation is str:
        return isinstance(value, str)
    if annotation is type(None):
        return value is None
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin in (types.UnionType, typing.Union):
        return any(_fits(value, a) for a in args)
    if origin is tuple:
        return isinstance(value, list) and all(_fits(v, args[0]) for v in value)
    return False


def _trial(path: Path, number: int, raw: Any) -> TrialResult:
    if not isinstance(raw, dict):
        raise ExportFileError(path, number, f"expected a trial object, not {raw!r}")
    hints = typing.get_type_hints(TrialResult)
    names = [f.name for f in fields(TrialResult)]
    missing = [n for n in names if n not in raw]
    unknown = sorted(set(raw) - set(names))
    if missing or unknown:
        problems = ([f"missing {', '.join(missing)}"] if missing else []) + (
            [f"unknown {', '.join(unknown)}"] if unknown else [])
        problem = "; ".join(problems)
        raise ExportFileError(path, number, f"not a trial: {problem}")
    wrong = [f"{n} {raw[n]!r}" for n in names if not _fits(raw[n], hints[n])]
    if wrong:
        raise ExportFileError(path, number, f"bad values: {', '.join(wrong)}")
    values = {n: float(raw[n]) if hints[n] is float else raw[n] for n in names}
    try:
        return TrialResult.from_dict(values)
    except ValueError as error:
        raise ExportFileError(path, number, str(error)) from None


def _no_constant(name: str) -> Any:
    raise ValueError(f"{name} is not a JSON number")


def read_jsonl(path: Path) -> tuple[dict[str, str], list[TrialResult]]:
    """The provenance and the trials (in file order) of an export made by `export_jsonl`.

    Raises:
        ExportFileError: the file cannot be read or is not UTF-8; a line that is not JSON,
            a first line that is not `{"provenance": {name: text}}`, a trial line with a
            field missing, unknown or of the wrong type, a trial twice, or no provenance
            (each names the line).
    """
    try:
        text = path.read_bytes().decode("utf-8")
    except OSError as error:
        raise ExportFileError(path, 0, f"cannot read: {error.strerror or error}") from None
    except UnicodeDecodeError as error:
        raise ExportFileError(path, 0, f"not UTF-8 (byte {error.start})") from None
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()  # the last line's newline
    if not lines:
        raise ExportFileError(path, 0, "empty; expected a provenance line, then one trial a "
                                       "line")
    decoded: list[Any] = []
    for number, line in enumerate(lines, start=1):
        try:
            decoded.append(json.loads(line, parse_constant=_no_constant))
        except ValueError as error:
            raise ExportFileError(path, number, f"not JSON ({error})") from None
    head = decoded[0]
    if (not isinstance(head, dict) or list(head) != [_PROVENANCE]
            or not isinstance(head[_PROVENANCE], dict)
            or not all(isinstance(v, str) for v in head[_PROVENANCE].values())):
        raise ExportFileError(path, 1, 'expected {"provenance": {name: text, ...}} first, '
                                       f"not {lines[0][:200]}")
    results: list[TrialResult] = []
    seen: dict[tuple[str, str, int, str, str, str], int] = {}
    for number, raw in enumerate(decoded[1:], start=2):
        result = _trial(path, number, raw)
        if result.key in seen:
            raise ExportFileError(path, number, f"trial {result.key} is already on line "
                                                f"{seen[result.key]}")
        seen[result.key] = number
        results.append(result)
    return dict(head[_PROVENANCE]), results
