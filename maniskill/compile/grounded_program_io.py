"""Grounded program files (kind GroundedProgram): what `msf trajectory` compiles.

```yaml
apiVersion: maniskill/v1
kind: GroundedProgram
metadata: {instruction: "...", seed: 0}
holding: {}                        # object -> arm, for objects in a gripper at the start
steps:
  - index: 0
    skill: Grasp
    mode: lift
    artifact: ../../skills/filled/Grasp/red-lego--4f1ab33f1eb8.yaml   # relative to this file
    keypoints:
      - {label: grasp_left, position: [x, y, z], normal: [nx, ny, nz]}   # metres, base_link
    held: {name: red lego, dimensions: {height: 0.04, ...}, points: [[x, y, z], ...]}
    target: null
    obstacles: []
    table_height: 0.75
```

Perception writes these (`msf ground`); the benchmark's synthetic grounding too.
"""

from pathlib import Path
from typing import Any

import numpy as np

from maniskill.artifacts.atomic_write import write_atomic
from maniskill.artifacts.filled_skill import load_filled
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.artifacts.hashing import content_hash
from maniskill.artifacts.skill_library_document import API_VERSION
from maniskill.artifacts.yaml_io import dump_yaml
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.exceptions import ArtifactError, CompileError, FileFieldError
from maniskill.library import SkillLibrary
from maniskill.robot.facts import ARM_SIDES
from maniskill.yaml_fields import YamlField

KIND = "GroundedProgram"


class GroundedFileError(FileFieldError, CompileError):
    """A grounded program file that is missing, malformed or names what does not exist."""


class _Field(YamlField):
    error_type = GroundedFileError


def _geometry(node: _Field) -> ObjectGeometry | None:
    if node.value is None:
        return None
    dims = {key: child.number() for key, child in node["dimensions"].items()}
    points = [p.vector(3) for p in node["points"].sequence()]
    if not points:
        raise node["points"].fail("expected at least one point")
    return ObjectGeometry(node["name"].text(), np.array(points), dims)


def load_grounded_program(
    path: Path, library: SkillLibrary
) -> tuple[tuple[GroundedStep, ...], dict[str, str], dict[str, Any]]:
    """The steps, the initial holdings (object -> arm) and the metadata of a file.

    Each step's FilledSkill is read and validated; its content hash goes with it.

    Raises:
        GroundedFileError: the file is malformed (file and field named).
        ArtifactError: a step's artifact is missing or invalid.
    """
    root = _Field.load(path)
    if root.get("kind", None).value != KIND or root.get("apiVersion", None).value != API_VERSION:
        raise root.fail(f"not a {API_VERSION} {KIND} document")
    schema = filled_skill_schema(library)
    steps: list[GroundedStep] = []
    for node in root["steps"].sequence():
        skill = node["skill"].choice(sorted(library.atomic))
        artifact_path = path.parent / node["artifact"].text()
        try:
            artifact = load_filled(artifact_path, schema)
        except ArtifactError as error:
            raise node["artifact"].fail(str(error)) from None
        if artifact["metadata"]["skill"] != skill:
            raise node["artifact"].fail(
                f"is a {artifact['metadata']['skill']} artifact, not {skill}"
            )
        keypoints = tuple(
            GroundedKeypoint(
                k["label"].text(),
                np.array(k["position"].vector(3)),
                None if k.get("normal", None).value is None else np.array(k["normal"].vector(3)),
            )
            for k in node["keypoints"].sequence()
        )
        mode = node.get("mode", None).value
        steps.append(
            GroundedStep(
                index=node["index"].integer(),
                skill=skill,
                mode=str(mode) if mode is not None else None,
                artifact=artifact,
                artifact_hash=content_hash(artifact),
                keypoints=keypoints,
                held=_geometry(node.get("held", None)),
                target=_geometry(node.get("target", None)),
                obstacles=tuple(
                    g for g in (_geometry(o) for o in node.get("obstacles", []).sequence()) if g
                ),
                table_height=node.get("table_height", 0.75).number(),
            )
        )
    holding = {
        name: child.choice(ARM_SIDES) for name, child in root.get("holding", {}).items()
    }
    metadata = root.get("metadata", {}).mapping()
    return tuple(steps), holding, metadata


def _geometry_data(geometry: ObjectGeometry | None) -> dict[str, Any] | None:
    if geometry is None:
        return None
    return {
        "name": geometry.name,
        "dimensions": {k: round(float(v), 6) for k, v in geometry.dimensions.items()},
        "points": [[round(float(c), 6) for c in p] for p in geometry.points],
    }


def write_grounded_program(
    path: Path,
    steps: list[GroundedStep],
    artifact_paths: list[Path],
    metadata: dict[str, Any] | None = None,
    holding: dict[str, str] | None = None,
) -> None:
    """Writes a grounded program file (atomically); artifacts are referenced relative to it."""
    entries = []
    for step, artifact in zip(steps, artifact_paths, strict=True):
        entries.append(
            {
                "index": step.index,
                "skill": step.skill,
                "mode": step.mode,
                "artifact": _relative(artifact, path.parent),
                "keypoints": [
                    {
                        "label": k.label,
                        "position": [round(float(c), 6) for c in k.position],
                        "normal": None
                        if k.normal is None
                        else [round(float(c), 6) for c in k.normal],
                    }
                    for k in step.keypoints
                ],
                "held": _geometry_data(step.held),
                "target": _geometry_data(step.target),
                "obstacles": [_geometry_data(o) for o in step.obstacles],
                "table_height": step.table_height,
            }
        )
    document = {
        "apiVersion": API_VERSION,
        "kind": KIND,
        "metadata": metadata or {},
        "holding": holding or {},
        "steps": entries,
    }
    write_atomic(path, dump_yaml(document))


def _relative(target: Path, folder: Path) -> str:
    import os

    return Path(os.path.relpath(target.resolve(), folder.resolve())).as_posix()
