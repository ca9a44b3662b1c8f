"""An evaluation's results: one SQLite database (write-ahead log) per results folder, one
row per finished trial, committed as each trial ends.

A crash, `kill -9` or Ctrl-C loses no finished trial, and running the same command again
skips what is done. The database records what produced it (`provenance`); opening it for
more trials with anything else refused, so that results are never mixed.
"""

import json
import sqlite3
from collections.abc import Iterator, Mapping
from contextlib import closing
from dataclasses import fields
from pathlib import Path
from typing import Any

from maniskill.eval.trial_result import TrialResult
from maniskill.exceptions import ManiskillError

#: The database's file name inside a results folder.
DATABASE_NAME = "results.sqlite"
_KEY = ("suite", "unit", "idx", "method", "grounder", "noise")
_TYPES = {bool: "INTEGER", int: "INTEGER", float: "REAL", str: "TEXT"}


class ResultsFolderError(ManiskillError):
    """A results folder that cannot be used: not ours, or made by something else."""


def _columns() -> list[str]:
    # `index` is an SQL keyword: the trial's number is stored as idx.
    return ["idx" if f.name == "index" else f.name for f in fields(TrialResult)]


class ResultsDatabase:
    """The results of one folder (see the module docstring)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.connection = sqlite3.connect(path, timeout=30.0, isolation_level=None)
        self.connection.execute("PRAGMA journal_mode=WAL")
        self.connection.execute("PRAGMA synchronous=FULL")  # a committed row survives power loss

    @classmethod
    def open(cls, folder: Path, provenance: Mapping[str, str] | None = None) -> "ResultsDatabase":
        """The database in `folder`, made there when absent (with `provenance`); when it
        exists and `provenance` is given, it must be what made it.

        Raises:
            ResultsFolderError: the folder holds other files but no database, the database
                is not one of ours, it was made by something else (each value that differs),
                or it is missing where only reading (`provenance` None).
        """
        path = folder / DATABASE_NAME
        if not path.is_file():
            if provenance is None:
                raise ResultsFolderError(f"{folder}: no results here ({DATABASE_NAME} is "
                                         "missing); run msf eval --out with this folder first")
            if folder.is_dir() and any(folder.iterdir()):
                raise ResultsFolderError(f"{folder}: not a results folder (it holds other "
                                         f"files and no {DATABASE_NAME}); choose an empty or "
                                         "new folder")
            folder.mkdir(parents=True, exist_ok=True)
            database = cls(path)
            database._create(provenance)
            return database
        try:
            database = cls(path)
            recorded = database.provenance()
        except sqlite3.DatabaseError as error:
            raise ResultsFolderError(f"{path}: not a results database of msf eval "
                                     f"({error})") from None
        if provenance is not None and recorded != dict(provenance):
            differs = [f"{k}: {recorded.get(k)!r} here, {provenance.get(k)!r} now"
                       for k in sorted(set(recorded) | set(provenance))
                       if recorded.get(k) != provenance.get(k)]
            database.close()
            raise ResultsFolderError(f"{path}: made by something else, refusing to mix "
                                     f"results ({'; '.join(differs)}); use another --out")
        return database

    def _create(self, provenance: Mapping[str, str]) -> None:
        types = {("idx" if f.name == "index" else f.name): f.type for f in fields(TrialResult)}
        columns = ", ".join(f"{name} {_sql_type(types[name])}" for name in _columns())
        with self.connection:
            self.connection.execute("BEGIN")
            self.connection.execute("CREATE TABLE provenance (key TEXT PRIMARY KEY, "
                                    "value TEXT NOT NULL)")
            self.connection.execute(f"CREATE TABLE trials ({columns}, "
                                    f"PRIMARY KEY ({', '.join(_KEY)}))")
            self.connection.executemany("INSERT INTO provenance VALUES (?, ?)",
                                        sorted(provenance.items()))

    def provenance(self) -> dict[str, str]:
        """What made it."""
        rows = self.connection.execute("SELECT key, value FROM provenance ORDER BY key")
        return {str(k): str(v) for k, v in rows}

    def done(self) -> set[tuple[str, str, int, str, str, str]]:
        """The keys of the trials it holds."""
        rows = self.connection.execute(f"SELECT {', '.join(_KEY)} FROM trials")
        return {(str(a), str(b), int(c), str(d), str(e), str(f)) for a, b, c, d, e, f in rows}

    def add(self, result: TrialResult) -> None:
        """Stores one result, committed before it returns (a trial already stored is an
        error: the runner skips what is done)."""
        row = result.as_dict()
        row["step_calls"] = json.dumps(row["step_calls"])
        values = [row["index" if c == "idx" else c] for c in _columns()]
        marks = ", ".join("?" for _ in values)
        with self.connection:
            self.connection.execute(f"INSERT INTO trials ({', '.join(_columns())}) "
                                    f"VALUES ({marks})", values)

    def results(self) -> Iterator[TrialResult]:
        """Every stored result, in key order."""
        cursor = self.connection.execute(f"SELECT {', '.join(_columns())} FROM trials "
                                         f"ORDER BY {', '.join(_KEY)}")
        for values in cursor:
            raw: dict[str, Any] = dict(zip(_columns(), values, strict=True))
            raw["index"] = raw.pop("idx")
            raw["step_calls"] = json.loads(raw["step_calls"])
            yield TrialResult.from_dict(raw)

    def close(self) -> None:
        """Closes the connection (the WAL is checkpointed into the database file)."""
        with closing(self.connection):
            pass


def _sql_type(annotation: object) -> str:
    text = str(annotation)
    if text.startswith("tuple"):
        return "TEXT"  # JSON
    for python, sql in _TYPES.items():
        if python.__name__ in text:
            return sql
    return "TEXT"
