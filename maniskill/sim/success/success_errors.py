"""The errors of the success predicates; all are `SceneError`s (bad input, exit code 1)."""

from collections.abc import Iterable

from maniskill.exceptions import SceneError
from maniskill.yaml_fields import choices


class UnknownPredicateError(SceneError):
    """A success predicate name the registry does not have; keeps the name and the known."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown success predicate '{name}'; known: {choices(self.known)}")


class PredicateWorldError(SceneError):
    """A predicate evaluated on a world that lacks what it reads; keeps the predicate, the
    missing name and what the world has."""

    def __init__(self, predicate: str, missing: str, known: Iterable[str]) -> None:
        self.predicate = predicate
        self.missing = missing
        self.known = tuple(sorted(known))
        super().__init__(f"success predicate '{predicate}': the world has no '{missing}'; "
                         f"it has: {choices(self.known) or 'none'}")
