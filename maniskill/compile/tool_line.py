"""Straight tool lines in joint space: the poses of a line, the IK that follows one with
continuity, and the search for another arm branch when the one the arm is in cannot follow.

A line is followed by solving each pose from the previous solution without restarts (a
restart could land on another branch and leave the line); a solution whose joints jump more
than `max_joint_jump` [rad] from the previous one is refused as discontinuous. Whether a
line can be followed depends on the branch it is entered in: the configuration a free move
chose for its start knows nothing of the line after it, and may sit where the line runs
into a joint limit or a self-collision. `traced_back` then solves the line's far end
from other starts and follows the line backwards to its beginning: where that succeeds,
the free move has a start from which the line can be followed.
"""

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation, Slerp

from maniskill.compile.ik import ArmIK
from maniskill.compile.trajectory_errors import IKFailed, IKStatus
from maniskill.compile.waypoint import Waypoint
from maniskill.robot.pose import Pose

Vector = NDArray[np.float64]

#: How many other ends of a line `traced_back` tries (random starts of its far end).
BRANCH_TRIES = 8


def tool_line(start: Pose, goal: Pose, max_step_m: float, max_rotation_rad: float) -> list[Pose]:
    """Poses from `start` to `goal` (both included), at most `max_step_m` [m] of travel and
    `max_rotation_rad` [rad] of rotation apart: position linear, rotation slerp."""
    distance, angle = start.distance_to(goal)
    count = max(1, int(np.ceil(max(distance / max_step_m, angle / max_rotation_rad))))
    fractions = np.linspace(0.0, 1.0, count + 1)
    slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([start.rotation, goal.rotation])))
    rotations = slerp(fractions).as_matrix()
    return [
        Pose(
            goal.frame,
            goal.reference,
            start.position + f * (goal.position - start.position),
            rotations[k],
        )
        for k, f in enumerate(fractions)
    ]


def waypoint_tolerance(waypoint: Waypoint) -> tuple[float, float]:
    """`waypoint`'s position [m] and orientation [rad] tolerances, as the IK takes them."""
    return waypoint.position_tolerance_m, float(np.radians(waypoint.orientation_tolerance_deg))


def follow_line(
    solver: ArmIK,
    poses: Sequence[Pose],
    waypoint: Waypoint,
    q: Vector,
    max_joint_jump: float,
) -> list[Vector]:
    """The full configurations reaching `poses` in turn from `q` (not included), each
    solved from the one before within `waypoint`'s tolerances; the last is refined. A line
    followed only within the tolerances can lag behind it (a solution already within the
    band does not move) and catch up in one step that looks like a jump: where one does,
    the line is followed again with every pose refined.

    Raises:
        IKFailed: a pose cannot be reached from the one before, or only by a jump.
    """
    try:
        return _follow(solver, poses, waypoint, q, max_joint_jump, refine_all=False)
    except IKFailed as error:
        if error.status is not IKStatus.DISCONTINUOUS:
            raise
    return _follow(solver, poses, waypoint, q, max_joint_jump, refine_all=True)


def _follow(solver: ArmIK, poses: Sequence[Pose], waypoint: Waypoint, q: Vector,
            max_joint_jump: float, refine_all: bool) -> list[Vector]:
    tolerance = waypoint_tolerance(waypoint)
    yaw = float(np.radians(waypoint.yaw_tolerance_deg))
    solutions: list[Vector] = []
    for number, pose in enumerate(poses, start=1):
        solution = solver.solve(pose, *tolerance, q, restarts=0,
                                refine=refine_all or number == len(poses), yaw_tolerance=yaw)
        jump = float(np.max(np.abs(solution.q[solver.indices] - q[solver.indices])))
        if jump > max_joint_jump:
            raise IKFailed(
                pose,
                (solution.position_error, solution.orientation_error),
                solver.options.seed,
                status=IKStatus.DISCONTINUOUS,
                arm=solver.arm,
            )
        q = solution.q.copy()
        solutions.append(q)
    return solutions


def traced_back(
    solver: ArmIK,
    entry: Waypoint,
    chain: Sequence[Waypoint],
    q: Vector,
    max_joint_jump: float,
    max_step_m: float,
    max_rotation_rad: float,
) -> tuple[Vector, list[list[Vector]]] | None:
    """Another branch for the straight lines `chain` (linear waypoints, in order) entered
    at the waypoint `entry`: the configuration at `entry` and, per waypoint of `chain`, the
    configurations of its line in forward order, found by solving the chain's last pose
    from `BRANCH_TRIES` random starts (the other joints where `q` has them) and following
    the lines backwards. None where no start gets back to `entry`."""
    rng = np.random.default_rng(solver.options.seed)
    poses = [entry.pose, *(w.pose for w in chain)]
    last = chain[-1]
    tolerance = waypoint_tolerance(last)
    for _ in range(BRANCH_TRIES):
        start = np.array(q, dtype=float)
        start[solver.indices] = rng.uniform(solver.lower, solver.upper)
        try:
            end = solver.solve(last.pose, *tolerance, start, restarts=0,
                               yaw_tolerance=float(np.radians(last.yaw_tolerance_deg)))
            current = end.q.copy()
            backwards: list[list[Vector]] = []
            # Line k runs from poses[k] to poses[k + 1]; backwards, its points take line
            # k's tolerances and its start (the waypoint before) that waypoint's own.
            for k in range(len(chain) - 1, -1, -1):
                line = tool_line(poses[k + 1], poses[k], max_step_m, max_rotation_rad)[1:]
                arrival = entry if k == 0 else chain[k - 1]
                inner = follow_line(solver, line[:-1], chain[k], current, max_joint_jump)
                before = inner[-1] if inner else current
                landing = follow_line(solver, line[-1:], arrival, before, max_joint_jump)
                backwards.append([current, *inner])
                current = landing[-1]
        except IKFailed:
            continue
        # backwards[j] holds the line of chain[len - 1 - j] from its end towards its start.
        forward = [list(reversed(points)) for points in reversed(backwards)]
        return current, forward
    return None
