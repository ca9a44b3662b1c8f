"""Where over the table each arm reaches, per torso posture: the robot's reach map.

The map is measured once with the compiler's own IK (`maniskill/compile/reach_survey.py`,
`python -m maniskill.compile.reach_survey`) and shipped as `robots/r1lite/reach_map.yaml`,
so a layout reads it without solving anything. It holds, for each of robot.yaml's torso
postures and each arm, on a grid of table points:

- `top_down`: how many of the survey's tool yaws (each with its half-turn twin) the tool
  reaches pointing straight down at grasp height above the table;
- `carry`: the same at carry height, where a held object is brought over a target;
- `side`: whether a level tool, approached from the arm's shoulder (as side grasps are),
  reaches the point at side-grasp height.

A point between grid nodes is reached only when all four nodes around it are
(conservative). The file records the hash of the robot files it was measured from;
`ReachMap.check_robot` says when it is stale.
"""

import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import yaml

from maniskill.artifacts.hashing import files_hash
from maniskill.robot.robot_spec import default_robot_dir
from maniskill.sim.scene_errors import ReachMapError

#: The map's file in the robot folder.
REACH_MAP_FILE = "reach_map.yaml"
#: The robot files a map is measured from (their hash is recorded).
ROBOT_FILES = ("robot.yaml", "facts.yaml")

ReachKind = Literal["top_down", "carry", "side"]
REACH_KINDS: tuple[ReachKind, ...] = ("top_down", "carry", "side")


@dataclass(frozen=True)
class ReachGrid:
    """The table points of the survey [m] (base_link): x and y from their first value by
    `cell`, `nx` by `ny` nodes."""

    x0: float
    y0: float
    cell: float
    nx: int
    ny: int

    def node(self, i: int, j: int) -> tuple[float, float]:
        """The (x, y) [m] of node (i, j)."""
        return (round(self.x0 + i * self.cell, 6), round(self.y0 + j * self.cell, 6))

    def nodes(self) -> Iterator[tuple[int, int]]:
        """Every node's (i, j), x-major."""
        for i in range(self.nx):
            for j in range(self.ny):
                yield i, j

    def around(self, x: float, y: float) -> tuple[tuple[int, int], ...]:
        """The nodes of the grid cell holding (x, y) (one node when on it; none outside)."""
        fi, fj = (x - self.x0) / self.cell, (y - self.y0) / self.cell
        if not (-1e-9 <= fi <= self.nx - 1 + 1e-9 and -1e-9 <= fj <= self.ny - 1 + 1e-9):
            return ()
        lo_i, lo_j = math.floor(fi + 1e-9), math.floor(fj + 1e-9)
        hi_i = lo_i if abs(fi - lo_i) < 1e-9 else lo_i + 1
        hi_j = lo_j if abs(fj - lo_j) < 1e-9 else lo_j + 1
        return tuple({(a, b) for a in (lo_i, min(hi_i, self.nx - 1))
                      for b in (lo_j, min(hi_j, self.ny - 1))})


@dataclass(frozen=True)
class ReachSurveySettings:
    """How the map was measured: the heights [m] above the table of the top-down, carry
    and side tools, the tool yaws [deg] of the top-down and carry tools (each with its
    twin), and the IK's tolerances [m, deg] and random restarts."""

    grasp_height: float
    carry_height: float
    side_height: float
    yaws_deg: tuple[float, ...]
    position_tolerance: float
    orientation_tolerance_deg: float
    restarts: int


@dataclass(frozen=True, eq=False)
class ReachMap:
    """The measured reach (see the module docstring): `counts[(posture, arm, kind)]` is an
    `nx` x `ny` array of reached tool yaws (top_down, carry) or 0/1 (side); `robot_hash`
    the robot files' hash it was measured from; `hand_width` [m] the gripper's width
    across its closing axis and `hand_thickness` [m] across the other (robot.yaml's gripper
    box)."""

    grid: ReachGrid
    settings: ReachSurveySettings
    counts: dict[tuple[str, str, str], np.ndarray]
    robot_hash: str
    hand_width: float
    hand_thickness: float

    @property
    def postures(self) -> tuple[str, ...]:
        """The torso postures surveyed, in robot.yaml's order."""
        return tuple(dict.fromkeys(p for p, _, _ in self.counts))

    @property
    def arms(self) -> tuple[str, ...]:
        """The arms surveyed."""
        return tuple(dict.fromkeys(a for _, a, _ in self.counts))

    def full(self, kind: ReachKind) -> int:
        """The count that means "reached whatever the tool's yaw" for `kind`."""
        return len(self.settings.yaws_deg) if kind != "side" else 1

    def reached(self, posture: str, arm: str, kind: ReachKind, x: float, y: float) -> bool:
        """Whether `arm`, the torso at `posture`, reaches (x, y) [m] with the `kind` tool
        at every surveyed yaw (side: at all), on all nodes around the point."""
        return (posture, arm) in self.reached_from(kind, x, y)

    @functools.cached_property
    def _node_reach(self) -> dict[str, list[list[frozenset[tuple[str, str]]]]]:
        """Per kind and node, the (posture, arm) pairs reaching it at every yaw."""
        return {kind: [[frozenset((p, a) for p in self.postures for a in self.arms
                                  if int(self.counts[(p, a, kind)][i, j]) >= self.full(kind))
                        for j in range(self.grid.ny)] for i in range(self.grid.nx)]
                for kind in REACH_KINDS}

    def reached_from(self, kind: ReachKind, x: float, y: float) -> frozenset[tuple[str, str]]:
        """The (posture, arm) pairs that reach (x, y) [m] with the `kind` tool at every
        surveyed yaw, on all nodes around the point."""
        nodes = self.grid.around(x, y)
        if not nodes:
            return frozenset()
        table = self._node_reach[kind]
        return frozenset.intersection(*(table[i][j] for i, j in nodes))

    def grasped_from(self, x: float, y: float) -> frozenset[tuple[str, str]]:
        """The (posture, arm) pairs that reach (x, y) [m] top-down, at any yaw."""
        return self.reached_from("top_down", x, y)

    def carried_to(self, x: float, y: float) -> frozenset[tuple[str, str]]:
        """The (posture, arm) pairs that bring a top-down tool over (x, y) [m] at carry
        height, at any yaw."""
        return self.reached_from("carry", x, y)

    def reaches(self, x: float, y: float) -> bool:
        """Whether some arm in some posture reaches (x, y) [m] top-down."""
        return bool(self.grasped_from(x, y))

    def check_robot(self, robot_dir: Path | None = None) -> None:
        """Raises ReachMapError when the robot files have changed since the survey."""
        now = robot_files_hash(robot_dir)
        if now != self.robot_hash:
            raise ReachMapError(
                f"the reach map was measured for robot files {self.robot_hash[:19]}..., "
                f"they are now {now[:19]}...; run `python -m maniskill.compile.reach_survey`")

    def as_yaml(self) -> str:
        """The map as its file's text (rows x-major, one digit per node along y)."""
        s = self.settings
        maps: dict[str, dict[str, dict[str, list[str]]]] = {}
        for (posture, arm, kind), grid in self.counts.items():
            rows = ["".join(str(int(v)) for v in row) for row in grid]
            maps.setdefault(posture, {}).setdefault(arm, {})[kind] = rows
        data = {
            "robot_files": self.robot_hash,
            "hand_width_m": self.hand_width,
            "hand_thickness_m": self.hand_thickness,
            "grid": {"x0_m": self.grid.x0, "y0_m": self.grid.y0, "cell_m": self.grid.cell,
                     "nx": self.grid.nx, "ny": self.grid.ny},
            "survey": {"grasp_height_m": s.grasp_height, "carry_height_m": s.carry_height,
                       "side_height_m": s.side_height, "yaws_deg": list(s.yaws_deg),
                       "position_tolerance_m": s.position_tolerance,
                       "orientation_tolerance_deg": s.orientation_tolerance_deg,
                       "restarts": s.restarts},
            "maps": maps,
        }
        header = ("# Generated by `python -m maniskill.compile.reach_survey`; do not edit.\n"
                  "# Rows: x from x0 by cell; one digit per y node from y0 by cell: how many\n"
                  "# surveyed tool yaws reach the node (side: 1 reached, 0 not).\n")
        return header + yaml.safe_dump(data, sort_keys=False, width=200)


def robot_files_hash(robot_dir: Path | None = None) -> str:
    """The hash of the robot files a reach map is measured from."""
    folder = default_robot_dir() if robot_dir is None else robot_dir
    return files_hash([folder / name for name in ROBOT_FILES])


def parse_reach_map(text: str, where: str) -> ReachMap:
    """A reach map from its file's text.

    Raises:
        ReachMapError: the text is not a reach map (what is wrong, and where).
    """
    try:
        data = yaml.safe_load(text)
        g, s = data["grid"], data["survey"]
        grid = ReachGrid(float(g["x0_m"]), float(g["y0_m"]), float(g["cell_m"]),
                         int(g["nx"]), int(g["ny"]))
        settings = ReachSurveySettings(
            float(s["grasp_height_m"]), float(s["carry_height_m"]), float(s["side_height_m"]),
            tuple(float(v) for v in s["yaws_deg"]), float(s["position_tolerance_m"]),
            float(s["orientation_tolerance_deg"]), int(s["restarts"]))
        counts: dict[tuple[str, str, str], np.ndarray] = {}
        for posture, arms in data["maps"].items():
            for arm, kinds in arms.items():
                for kind in REACH_KINDS:
                    rows = kinds[kind]
                    array = np.array([[int(c) for c in row] for row in rows], dtype=np.int8)
                    if array.shape != (grid.nx, grid.ny):
                        raise ValueError(f"maps.{posture}.{arm}.{kind} is {array.shape}, "
                                         f"not {grid.nx} x {grid.ny}")
                    counts[(str(posture), str(arm), kind)] = array
        return ReachMap(grid, settings, counts, str(data["robot_files"]),
                        float(data["hand_width_m"]), float(data["hand_thickness_m"]))
    except (KeyError, TypeError, ValueError, yaml.YAMLError) as error:
        raise ReachMapError(f"{where}: not a reach map: {error}") from None


def reach_map_path(robot_dir: Path | None = None) -> Path:
    """Where the robot's reach map lives."""
    return (default_robot_dir() if robot_dir is None else robot_dir) / REACH_MAP_FILE


def load_reach_map(robot_dir: Path | None = None) -> ReachMap:
    """The reach map shipped with the robot in `robot_dir` (default: the R1-Lite).

    Raises:
        ReachMapError: the file is missing or malformed.
    """
    path = reach_map_path(robot_dir)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ReachMapError(f"{path}: cannot read the reach map ({error.strerror}); run "
                            "`python -m maniskill.compile.reach_survey`") from None
    return parse_reach_map(text, str(path))


@functools.lru_cache(maxsize=1)
def default_reach_map() -> ReachMap:
    """The shipped robot's reach map, read once per process.

    Raises:
        ReachMapError: the shipped file is missing or malformed.
    """
    return load_reach_map()
