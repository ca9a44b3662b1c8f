"""Typed reading of a scene or object-library YAML file, reporting the file and the field.

`SceneYaml` wraps one value of a loaded document with its file and dotted field path;
every accessor returns the value in the asked type or raises `SceneFileError` naming the
file, the field and what was expected.
"""

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import yaml

from maniskill.sim.scene_errors import SceneFileError, choices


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
class SceneYaml:
    """One value of a YAML file, with where it came from (`path`, dotted `field`)."""

    path: Path
    field: str
    value: object

    @classmethod
    def load(cls, path: Path) -> "SceneYaml":
        """Reads and parses `path`; the root must be a mapping.

        Raises:
            SceneFileError: the file is missing, not YAML, or its root is not a mapping.
        """
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as error:
            raise SceneFileError(path, "", f"cannot read: {error.strerror}") from None
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            raise SceneFileError(path, "", f"not valid YAML{where}") from None
        node = cls(path, "", value)
        node.mapping()
        return node

    def fail(self, problem: str) -> SceneFileError:
        """The error for this field (to raise)."""
        return SceneFileError(self.path, self.field, problem)

    def _sub(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.field}[{key}]"
        return f"{self.field}.{key}" if self.field else key

    def mapping(self) -> dict[str, object]:
        """The value as a mapping with string keys.

        Raises:
            SceneFileError: it is not a mapping.
        """
        if not isinstance(self.value, dict):
            raise self.fail(f"expected a mapping, got {_kind(self.value)}")
        return {str(k): v for k, v in self.value.items()}

    def has(self, key: str) -> bool:
        """Whether the mapping has `key`."""
        return key in self.mapping()

    def only(self, allowed: Iterable[str]) -> None:
        """Checks the mapping has no key outside `allowed`.

        Raises:
            SceneFileError: on the first unknown key, listing the allowed ones.
        """
        allowed = tuple(allowed)
        for key in self.mapping():
            if key not in allowed:
                raise SceneFileError(self.path, self._sub(key),
                                     f"unknown field; allowed here: {choices(allowed)}")

    def __getitem__(self, key: str) -> "SceneYaml":
        """The child `key` of a mapping.

        Raises:
            SceneFileError: not a mapping, or `key` is missing (the present keys listed).
        """
        items = self.mapping()
        if key not in items:
            known = ", ".join(items) or "none"
            raise SceneFileError(self.path, self._sub(key), f"missing (present here: {known})")
        return SceneYaml(self.path, self._sub(key), items[key])

    def get(self, key: str, default: object) -> "SceneYaml":
        """The child `key`, or a node holding `default` when the key is absent."""
        return SceneYaml(self.path, self._sub(key), self.mapping().get(key, default))

    def items(self) -> Iterator[tuple[str, "SceneYaml"]]:
        """(key, child) pairs of a mapping, in file order."""
        for key, value in self.mapping().items():
            yield key, SceneYaml(self.path, self._sub(key), value)

    def sequence(self, length: int | None = None) -> tuple["SceneYaml", ...]:
        """The children of a list (of exactly `length` items when given).

        Raises:
            SceneFileError: not a list, or of another length.
        """
        if not isinstance(self.value, list):
            raise self.fail(f"expected a list, got {_kind(self.value)}")
        if length is not None and len(self.value) != length:
            raise self.fail(f"expected {length} items, got {len(self.value)}")
        return tuple(SceneYaml(self.path, self._sub(i), v) for i, v in enumerate(self.value))

    def number(self) -> float:
        """The value as a finite float.

        Raises:
            SceneFileError: not a number, or not finite.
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
            SceneFileError: not a number, or not positive.
        """
        value = self.number()
        if value <= 0.0:
            raise self.fail(f"expected a positive number, got {value}")
        return value

    def integer(self) -> int:
        """The value as an int.

        Raises:
            SceneFileError: not an integer.
        """
        if isinstance(self.value, bool) or not isinstance(self.value, int):
            raise self.fail(f"expected an integer, got {_kind(self.value)}")
        return self.value

    def text(self) -> str:
        """The value as a non-empty string.

        Raises:
            SceneFileError: not a string, or empty.
        """
        if not isinstance(self.value, str) or not self.value.strip():
            raise self.fail(f"expected a non-empty string, got {_kind(self.value)}")
        return self.value

    def choice(self, known: Iterable[str]) -> str:
        """The value as one of `known`.

        Raises:
            SceneFileError: not a string, or not one of `known` (which are listed).
        """
        known = tuple(known)
        value = self.text()
        if value not in known:
            raise self.fail(f"'{value}' is not one of: {choices(known)}")
        return value

    def vector(self, length: int) -> tuple[float, ...]:
        """The value as a list of `length` finite numbers.

        Raises:
            SceneFileError: not such a list.
        """
        return tuple(item.number() for item in self.sequence(length))
