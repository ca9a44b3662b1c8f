"""Typed reading of the robot's YAML files (facts.yaml, robot.yaml): bad input is a
`RobotFileError` naming the file and the field (see `maniskill.yaml_fields`)."""

from maniskill.robot.errors import RobotFileError
from maniskill.yaml_fields import YamlField


class YamlNode(YamlField):
    """One value of a robot data file."""

    error_type = RobotFileError
