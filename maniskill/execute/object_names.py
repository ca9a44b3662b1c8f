"""The planner's object names ("cup", "red lego", "the towel") → scene instances, by the
object library's names, colours, groups and descriptions.

A name resolves to the instance whose id or library name it spells (words joined by `_`),
else to the one instance whose vocabulary (id, name, group and description words, and its
colour) contains its last word, the noun, and every other word. Two or more such
instances make it ambiguous; none makes it unknown.
"""

import re
from collections.abc import Mapping
from dataclasses import dataclass

from maniskill.exceptions import ManiskillError
from maniskill.sim.objects.object_spec import ObjectSpec

_FILLER = {"the", "a", "an", "of", "its", "it"}


class ObjectNameError(ManiskillError):
    """An instruction names an object the scene lacks, or one it cannot tell apart."""


class UnknownObject(ObjectNameError):
    """No scene object fits `name` (the scene's objects listed)."""

    def __init__(self, name: str, scene: str, known: list[str]) -> None:
        self.name, self.scene, self.known = name, scene, known
        super().__init__(f"no object '{name}' in scene '{scene}'; its objects: "
                         f"{', '.join(known)}")


class AmbiguousObject(ObjectNameError):
    """Several scene objects fit `name` (the candidates listed)."""

    def __init__(self, name: str, scene: str, candidates: list[str]) -> None:
        self.name, self.scene, self.candidates = name, scene, candidates
        super().__init__(f"'{name}' could be any of {', '.join(candidates)} in scene "
                         f"'{scene}'; name one of them")


def _words(text: str) -> list[str]:
    return [w for w in re.split(r"[^a-z0-9]+", text.lower()) if w]


def _singular(word: str) -> str:
    return word[:-1] if len(word) > 3 and word.endswith("s") and not word.endswith("ss") else word


@dataclass(frozen=True)
class SceneObjects:
    """The objects of scene `scene`: scene id → library record."""

    scene: str
    objects: Mapping[str, ObjectSpec]

    def _vocabulary(self, ident: str) -> set[str]:
        spec = self.objects[ident]
        words = {*_words(ident), *_words(spec.name), *_words(spec.group), *_words(spec.colour),
                 *_words(spec.description)}
        return {_singular(w) for w in words}

    def matching(self, name: str) -> list[str]:
        """Every scene id `name` fits ("cones": each cone), sorted; the planner's answer to
        "both cones" and "all the legos"."""
        words = [w for w in _words(name) if w not in _FILLER]
        wanted = {_singular(w) for w in words}
        return sorted(i for i in self.objects if words and wanted <= self._vocabulary(i))

    def resolve(self, name: str) -> str:
        """The scene id `name` stands for.

        Raises:
            UnknownObject: no object fits.
            AmbiguousObject: several fit.
        """
        words = [w for w in _words(name) if w not in _FILLER]
        joined = "_".join(words)
        exact = [i for i, s in self.objects.items() if joined in (i, s.name)]
        if len(exact) == 1:
            return exact[0]
        wanted = {_singular(w) for w in words}
        fits = sorted(i for i in self.objects if words and wanted <= self._vocabulary(i))
        if len(fits) == 1:
            return fits[0]
        if fits:
            raise AmbiguousObject(name, self.scene, fits)
        raise UnknownObject(name, self.scene, sorted(self.objects))
