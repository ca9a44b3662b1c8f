"""Where on the table the arms reach, sampled once from the robot model's forward kinematics.

Random arm configurations around home (the torso at home) are kept when the tool-centre
point is a little above the table with the gripper pointing down; a table point is
reachable by an arm when one kept sample lies within `radius` of it. No IK is solved.
A random walk from each kept sample (small joint steps, kept when still valid) fills the
band densely with few FK calls.
"""

import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from maniskill.robot import RobotModel, load_robot_model
from maniskill.robot.facts import ARM_SIDES

_CELL = 0.005
_EXTENT = (0.0, 1.0, -0.8, 0.8)  # x_min, x_max, y_min, y_max [m] of the lookup grid


@dataclass(frozen=True)
class ReachCriteria:
    """What counts as reaching the table: TCP `low`..`high` [m] above the table top, the
    approach axis within `tilt` [rad] of straight down, a sample within `radius` [m]."""

    low: float = 0.02
    high: float = 0.12
    tilt: float = 0.45
    radius: float = 0.03


@dataclass(frozen=True)
class ReachMap:
    """The kept tool-centre points (x, y) [m] in base_link of each arm."""

    points: dict[str, np.ndarray]
    criteria: ReachCriteria
    samples: int

    @functools.cached_property
    def _trees(self) -> dict[str, cKDTree]:
        return {side: cKDTree(points) for side, points in self.points.items()}

    @functools.cached_property
    def _grid(self) -> dict[str, np.ndarray]:
        """Per arm, whether each `_CELL` grid point of `_EXTENT` is reached."""
        xs = np.arange(_EXTENT[0], _EXTENT[1] + _CELL / 2, _CELL)
        ys = np.arange(_EXTENT[2], _EXTENT[3] + _CELL / 2, _CELL)
        grid = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
        result = {}
        for side, tree in self._trees.items():
            distance, _ = tree.query(grid, distance_upper_bound=self.criteria.radius + 1e-9)
            result[side] = (distance <= self.criteria.radius).reshape(len(xs), len(ys))
        return result

    def sides_reaching(self, x: float, y: float) -> tuple[str, ...]:
        """The arms that reach table point (x, y) [m] (base_link), pointing down (looked up
        on a 5 mm grid)."""
        i = round((x - _EXTENT[0]) / _CELL)
        j = round((y - _EXTENT[2]) / _CELL)
        found = []
        for side, grid in self._grid.items():
            if 0 <= i < grid.shape[0] and 0 <= j < grid.shape[1] and grid[i, j]:
                found.append(side)
        return tuple(found)

    def reaches(self, x: float, y: float) -> bool:
        """Whether either arm reaches (x, y) [m]."""
        return bool(self.sides_reaching(x, y))


def sample_reach_map(model: RobotModel, seed: int = 0, starts: int = 2500, walk: int = 5000,
                     criteria: ReachCriteria = ReachCriteria()) -> ReachMap:
    """Samples each arm's reach over the table from FK (`starts` uniform samples within
    ±0.9 rad of home, then `walk` random-walk steps of 0.12 rad from kept ones).

    Raises:
        RobotModelError: the robot model cannot be evaluated (bad files).
    """
    rng = np.random.default_rng(seed)
    table = model.spec.workspace.table_height
    down = np.array([0.0, 0.0, -1.0])
    points: dict[str, np.ndarray] = {}
    total = 0
    for side in ARM_SIDES:
        indices = list(model.group_indices(f"{side}_arm"))
        limits = np.array([model.operating_position_limits(model.joint_names[i])
                           for i in indices])

        def kept(arm: np.ndarray, side: str = side, indices: list[int] = indices
                 ) -> np.ndarray | None:
            q = model.home.copy()
            q[indices] = arm
            tcp = model.tcp_pose(q, side)
            height = tcp.position[2] - table
            upright = tcp.rotation[:, 0] @ down >= np.cos(criteria.tilt)
            if criteria.low <= height <= criteria.high and upright:
                return tcp.position[:2].copy()
            return None

        home = model.home[indices]
        found: list[np.ndarray] = []
        chain: list[np.ndarray] = []
        for _ in range(starts):
            arm = np.clip(home + rng.uniform(-0.9, 0.9, len(indices)), limits[:, 0],
                          limits[:, 1])
            point = kept(arm)
            if point is not None:
                found.append(point)
                chain.append(arm)
        for _ in range(walk if chain else 0):
            base = chain[int(rng.integers(len(chain)))]
            arm = np.clip(base + rng.normal(0.0, 0.12, len(indices)), limits[:, 0],
                          limits[:, 1])
            point = kept(arm)
            if point is not None:
                found.append(point)
                chain.append(arm)
        total += starts + walk
        points[side] = np.array(found).reshape(-1, 2)
    return ReachMap(points, criteria, total)


@functools.lru_cache(maxsize=1)
def default_reach_map() -> ReachMap:
    """The shipped robot's reach map (seed 0), sampled once per process.

    Raises:
        RobotModelError: the shipped robot files cannot be loaded.
    """
    return sample_reach_map(load_robot_model())
