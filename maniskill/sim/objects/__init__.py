"""The object library: the paper's 8 pick-and-place groups (30 instances) and targets."""

from maniskill.sim.objects.object_library import (
    LIBRARY_DIR,
    ObjectLibrary,
    load_object_library,
    read_object_library,
)
from maniskill.sim.objects.object_spec import (
    GROUPS,
    TARGET_GROUPS,
    CableSpec,
    ClothSpec,
    Kappa,
    ObjectSpec,
    Primitive,
)

__all__ = [
    "GROUPS",
    "LIBRARY_DIR",
    "TARGET_GROUPS",
    "CableSpec",
    "ClothSpec",
    "Kappa",
    "ObjectLibrary",
    "ObjectSpec",
    "Primitive",
    "load_object_library",
    "read_object_library",
]
