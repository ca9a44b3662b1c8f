"""Scene files (`examples/scenes/*.yaml`): which library objects a world holds, and where.

```yaml
apiVersion: maniskill/v1
kind: Scene
description: the paper's planner example
tasks: ["pick the red lego and place it into the black cup"]   # optional
objects:
  - object: red_lego            # a library instance (required)
    id: lego                    # optional; default: the object's name; unique
    position: [0.42, 0.12]      # optional, fixed (x, y) [m] in base_link
    yaw: 90                     # optional, fixed [deg]; default: random
success:                        # optional: each task's goal test (maniskill.sim.success)
  - {task: "pick the red lego and place it into the black cup", predicate: in_target,
     object: red_lego, target: black_cup}
```

A scene's name is its file's stem. Placement (seeded layout, reach, overlaps) is checked
when the scene is laid out (`scene_layout.lay_out`).
"""

import math
from dataclasses import dataclass
from pathlib import Path

from maniskill.resources import data_dir
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.scene_errors import SceneFileError, UnknownSceneError
from maniskill.sim.scene_yaml import SceneYaml
from maniskill.sim.success.task_success import TaskSuccess, read_task_success
from maniskill.yaml_fields import choices

API_VERSION = "maniskill/v1"
_TOP = ("apiVersion", "kind", "description", "tasks", "objects", "success")
_ENTRY = ("object", "id", "position", "yaw")


@dataclass(frozen=True)
class ObjectPlacement:
    """One object of a scene: its `id` in the world, the library `object`, an optional fixed
    `position` (x, y) [m] in base_link and `yaw` [rad], and its `field` in the file."""

    id: str
    object: str
    position: tuple[float, float] | None
    yaw: float | None
    field: str


@dataclass(frozen=True)
class SceneSpec:
    """A parsed scene file."""

    name: str
    path: Path
    description: str
    tasks: tuple[str, ...]
    objects: tuple[ObjectPlacement, ...]
    success: tuple[TaskSuccess, ...] = ()

    @property
    def ids(self) -> tuple[str, ...]:
        """The objects' ids, in file order."""
        return tuple(p.id for p in self.objects)


def _placement(node: SceneYaml, library: ObjectLibrary) -> ObjectPlacement:
    node.only(_ENTRY)
    name = node["object"].text()
    if name not in library.objects:
        raise node["object"].fail(f"unknown object '{name}'; known: {choices(library.names)}")
    ident = node["id"].text() if node.has("id") else name
    if not ident.replace("_", "").isalnum():
        raise node["id"].fail(f"'{ident}' must be letters, digits and '_'")
    position = None
    if node.has("position"):
        x, y = node["position"].vector(2)
        position = (x, y)
    yaw = math.radians(node["yaw"].number()) if node.has("yaw") else None
    return ObjectPlacement(ident, name, position, yaw, node.field)


def load_scene_spec(path: Path, library: ObjectLibrary | None = None) -> SceneSpec:
    """Reads a scene file.

    Raises:
        SceneFileError: the file is missing or malformed, a field is missing or unknown, an
            object is not in the library (the known ones listed), an id repeats, or a
            success entry names an unknown task, predicate or object.
    """
    library = load_object_library() if library is None else library
    root = SceneYaml.load(path)
    root.only(_TOP)
    root["apiVersion"].choice((API_VERSION,))
    root["kind"].choice(("Scene",))
    description = root["description"].text()
    tasks = tuple(item.text() for item in root.get("tasks", []).sequence())
    entries = root["objects"].sequence()
    if not entries:
        raise root["objects"].fail("a scene needs at least one object")
    placements: list[ObjectPlacement] = []
    for entry in entries:
        placement = _placement(entry, library)
        for other in placements:
            if other.id == placement.id:
                raise SceneFileError(path, f"{entry.field}.id", f"'{placement.id}' is already "
                                     f"the id of {other.field}; give each copy its own id")
        placements.append(placement)
    objects = {p.id: library.get(p.object) for p in placements}
    success = read_task_success(root.get("success", []), tasks, objects)
    return SceneSpec(path.stem, path, description, tasks, tuple(placements), success)


def scene_dir() -> Path:
    """The folder of the shipped scenes (`examples/scenes/`).

    Raises:
        FileNotFoundError: no such folder in the wheel or the checkout.
    """
    return data_dir("examples") / "scenes"


def scene_names(directory: Path | None = None) -> tuple[str, ...]:
    """The names (file stems) of the scenes in `directory` (default: the shipped ones)."""
    folder = scene_dir() if directory is None else directory
    return tuple(sorted(path.stem for path in folder.glob("*.yaml")))


def find_scene(name: str, directory: Path | None = None) -> Path:
    """The file of scene `name`, or `name` itself when it names a YAML file (whether it
    exists is for its reader to say: "file does not exist", not "unknown scene").

    Raises:
        UnknownSceneError: a name with no file in the scene folder (the known ones listed).
    """
    as_path = Path(name)
    if as_path.suffix in (".yaml", ".yml"):
        return as_path
    folder = scene_dir() if directory is None else directory
    path = folder / f"{name}.yaml"
    if not path.is_file():
        raise UnknownSceneError(name, scene_names(folder))
    return path
