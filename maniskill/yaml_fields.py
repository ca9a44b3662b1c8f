"""Typed reading of a YAML data file that reports the file and the field of bad input.

`YamlField` wraps one value of a loaded document with its file and dotted field path;
every accessor returns the value in the asked type or raises the subclass's
`error_type(path, field, problem)`, naming the file, the field and what was expected.
Each kind of data file (robot descriptions, scenes and objects) subclasses it with
its own error.
"""

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, Self

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.exceptions import FileFieldError


def choices(known: Iterable[str], limit: int = 40) -> str:
    """`known` sorted and joined with commas, at most `limit` shown."""
    names = sorted(known)
    shown = ", ".join(names[:limit])
    return shown + (f", … ({len(names) - limit} more)" if len(names) > limit else "")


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
class YamlField:
    """One value of a YAML file, with where it came from (`path`, dotted `field`)."""

    #: The error raised for bad input: `error_type(path, field, problem)`.
    error_type: ClassVar[type[FileFieldError]]

    path: Path
    field: str
    value: object

    @classmethod
    def load(cls, path: Path) -> Self:
        """Reads and parses `path` (see `read_yaml`); the root must be a mapping.

        Raises:
            the error type: the file is missing, too large, binary, not UTF-8, not YAML,
                has a key twice in a mapping, or its root is not a mapping.
        """
        value = read_yaml(path, lambda file, problem: cls.error_type(file, "", problem))
        node = cls(path, "", value)
        node.mapping()
        return node

    def fail(self, problem: str) -> FileFieldError:
        """The error for this field (to raise)."""
        return type(self).error_type(self.path, self.field, problem)

    def _sub(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.field}[{key}]"
        return f"{self.field}.{key}" if self.field else key

    def mapping(self) -> dict[str, object]:
        """The value as a mapping with string keys.

        Raises:
            the error type: it is not a mapping.
        """
        if not isinstance(self.value, dict):
            raise self.fail(f"expected a mapping, got {_kind(self.value)}")
        return {str(k): v for k, v in self.value.items()}

    def keys(self) -> tuple[str, ...]:
        """The mapping's keys, in file order."""
        return tuple(self.mapping())

    def has(self, key: str) -> bool:
        """Whether the mapping has `key`."""
        return key in self.mapping()

    def only(self, allowed: Iterable[str]) -> None:
        """Checks the mapping has no key outside `allowed`.

        Raises:
            the error type: on the first unknown key, listing the allowed ones.
        """
        allowed = tuple(allowed)
        for key in self.mapping():
            if key not in allowed:
                raise type(self).error_type(self.path, self._sub(key),
                                     f"unknown field; allowed here: {choices(allowed)}")

    def __getitem__(self, key: str) -> Self:
        """The child `key` of a mapping.

        Raises:
            the error type: not a mapping, or `key` is missing (the present keys listed).
        """
        items = self.mapping()
        if key not in items:
            known = ", ".join(items) or "none"
            raise type(self).error_type(
                self.path, self._sub(key), f"missing (present here: {known})"
            )
        return type(self)(self.path, self._sub(key), items[key])

    def get(self, key: str, default: object) -> Self:
        """The child `key`, or a node holding `default` when the key is absent."""
        return type(self)(self.path, self._sub(key), self.mapping().get(key, default))

    def items(self) -> Iterator[tuple[str, Self]]:
        """(key, child) pairs of a mapping, in file order."""
        for key, value in self.mapping().items():
            yield key, type(self)(self.path, self._sub(key), value)

    def sequence(self, length: int | None = None) -> tuple[Self, ...]:
        """The children of a list (of exactly `length` items when given).

        Raises:
            the error type: not a list, or of another length.
        """
        if not isinstance(self.value, list):
            raise self.fail(f"expected a list, got {_kind(self.value)}")
        if length is not None and len(self.value) != length:
            raise self.fail(f"expected {length} items, got {len(self.value)}")
        return tuple(type(self)(self.path, self._sub(i), v) for i, v in enumerate(self.value))

    def number(self) -> float:
        """The value as a finite float.

        Raises:
            the error type: not a number, or not finite.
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
            the error type: not a number, or not positive.
        """
        value = self.number()
        if value <= 0.0:
            raise self.fail(f"expected a positive number, got {value:g}")
        return value

    def integer(self) -> int:
        """The value as an int.

        Raises:
            the error type: not an integer.
        """
        if isinstance(self.value, bool) or not isinstance(self.value, int):
            raise self.fail(f"expected an integer, got {_kind(self.value)}")
        return self.value

    def positive_integer(self) -> int:
        """The value as an int > 0.

        Raises:
            the error type: not a positive integer.
        """
        value = self.value
        if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
            raise self.fail(f"expected a positive integer, got {_kind(value)}")
        return value

    def text(self, known: tuple[str, ...] | None = None) -> str:
        """The value as a non-empty string (one of `known`, in their order, when given).

        Raises:
            the error type: not a string, empty, or not one of `known`.
        """
        if not isinstance(self.value, str) or not self.value.strip():
            raise self.fail(f"expected a non-empty string, got {_kind(self.value)}")
        if known is not None and self.value not in known:
            raise self.fail(f"'{self.value}' is not one of: {', '.join(known)}")
        return self.value

    def names(self) -> tuple[str, ...]:
        """The value as a list of distinct non-empty strings.

        Raises:
            the error type: not such a list, or a name repeats.
        """
        names = tuple(item.text() for item in self.sequence())
        seen: set[str] = set()
        for name in names:
            if name in seen:
                raise self.fail(f"'{name}' is listed twice")
            seen.add(name)
        return names

    def choice(self, known: Iterable[str]) -> str:
        """The value as one of `known`.

        Raises:
            the error type: not a string, or not one of `known` (which are listed).
        """
        known = tuple(known)
        value = self.text()
        if value not in known:
            raise self.fail(f"'{value}' is not one of: {choices(known)}")
        return value

    def vector(self, length: int = 3) -> tuple[float, ...]:
        """The value as a list of `length` finite numbers.

        Raises:
            the error type: not such a list.
        """
        return tuple(item.number() for item in self.sequence(length))
