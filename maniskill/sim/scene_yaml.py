"""Typed reading of scene and object-library YAML files: bad input is a `SceneFileError`
naming the file and the field (see `maniskill.yaml_fields`)."""

from maniskill.sim.scene_errors import SceneFileError
from maniskill.yaml_fields import YamlField


class SceneYaml(YamlField):
    """One value of a scene or object-library file."""

    error_type = SceneFileError
