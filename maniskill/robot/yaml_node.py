"""Typed reading of a YAML document that reports the file and the field of bad input.

`YamlNode` wraps one value of a loaded document with its file and dotted field path;
every accessor either returns the value in the asked type or raises `RobotFileError`
naming the file, the field and what was expected.
"""

import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import yaml

from maniskill.robot.errors import RobotFileError


def _kind(value: object) -> str:
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"the boolean {value}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return f"{type(value).__name__} {value!r}"


@dataclass(frozen=True)
class YamlNode:
    """One value of a YAML file, with where it came from (`path`, dotted `field`)."""

    path: Path
    field: str
    value: object

    @classmethod
    def load(cls, path: Path) -> "YamlNode":
        """Reads and parses `path`; the root must be a mapping.

        Raises:
            RobotFileError: the file is missing, not YAML, or its root is not a mapping.
        """
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as error:
            raise RobotFileError(path, "", f"cannot read: {error.strerror}") from None
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            raise RobotFileError(path, "", f"not valid YAML{where}") from None
        node = cls(path, "", value)
        node.mapping()
        return node

    def fail(self, problem: str) -> RobotFileError:
        """The error for this field (to raise)."""
        return RobotFileError(self.path, self.field, problem)

    def _sub(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.field}[{key}]"
        return f"{self.field}.{key}" if self.field else key

    def mapping(self) -> dict[str, object]:
        """The value as a mapping with string keys.

        Raises:
            RobotFileError: it is not a mapping.
        """
        if not isinstance(self.value, dict):
            raise self.fail(f"expected a mapping, got {_kind(self.value)}")
        return {str(k): v for k, v in self.value.items()}

    def has(self, key: str) -> bool:
        """Whether the mapping has `key`."""
        return key in self.mapping()

    def keys(self) -> tuple[str, ...]:
        """The mapping's keys, in file order."""
        return tuple(self.mapping())

    def __getitem__(self, key: str) -> "YamlNode":
        """The child `key` of a mapping.

        Raises:
            RobotFileError: this is not a mapping, or `key` is missing (the known keys listed).
        """
        items = self.mapping()
        if key not in items:
            known = ", ".join(items) or "none"
            raise RobotFileError(self.path, self._sub(key), f"missing (present here: {known})")
        return YamlNode(self.path, self._sub(key), items[key])

    def get(self, key: str, default: object) -> "YamlNode":
        """The child `key`, or a node holding `default` when the key is absent."""
        items = self.mapping()
        return YamlNode(self.path, self._sub(key), items.get(key, default))

    def items(self) -> Iterator[tuple[str, "YamlNode"]]:
        """(key, child) pairs of a mapping, in file order."""
        for key, value in self.mapping().items():
            yield key, YamlNode(self.path, self._sub(key), value)

    def sequence(self, length: int | None = None) -> tuple["YamlNode", ...]:
        """The children of a list (of exactly `length` items when given).

        Raises:
            RobotFileError: not a list, or of another length.
        """
        if not isinstance(self.value, list):
            raise self.fail(f"expected a list, got {_kind(self.value)}")
        if length is not None and len(self.value) != length:
            raise self.fail(f"expected {length} items, got {len(self.value)}")
        return tuple(YamlNode(self.path, self._sub(i), v) for i, v in enumerate(self.value))

    def number(self) -> float:
        """The value as a finite float.

        Raises:
            RobotFileError: not a number, or not finite.
        """
        value = self.value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(f"expected a number, got {_kind(value)}")
        if not math.isfinite(value):
            raise self.fail(f"expected a finite number, got {value}")
        return float(value)

    def positive(self) -> float:
        """The value as a float > 0.

        Raises:
            RobotFileError: not a number, or not positive.
        """
        value = self.number()
        if value <= 0.0:
            raise self.fail(f"expected a positive number, got {value:g}")
        return value

    def integer(self) -> int:
        """The value as a positive int.

        Raises:
            RobotFileError: not a positive integer.
        """
        value = self.value
        if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
            raise self.fail(f"expected a positive integer, got {_kind(value)}")
        return value

    def text(self, choices: tuple[str, ...] | None = None) -> str:
        """The value as a non-empty string (one of `choices` when given).

        Raises:
            RobotFileError: not a string, empty, or not one of the choices.
        """
        value = self.value
        if not isinstance(value, str) or not value:
            raise self.fail(f"expected a name, got {_kind(value)}")
        if choices is not None and value not in choices:
            raise self.fail(f"'{value}' is not one of: {', '.join(choices)}")
        return value

    def vector(self, length: int = 3) -> tuple[float, ...]:
        """The value as a list of `length` finite numbers.

        Raises:
            RobotFileError: not such a list.
        """
        return tuple(item.number() for item in self.sequence(length))

    def names(self) -> tuple[str, ...]:
        """The value as a list of distinct non-empty strings.

        Raises:
            RobotFileError: not such a list, or a name repeats.
        """
        names = tuple(item.text() for item in self.sequence())
        seen: set[str] = set()
        for name in names:
            if name in seen:
                raise self.fail(f"'{name}' is listed twice")
            seen.add(name)
        return names
