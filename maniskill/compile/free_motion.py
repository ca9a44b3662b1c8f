"""Collision-free free moves: RRT-Connect in one arm's joint space (the project's only OMPL
import).

A free move normally goes in a straight joint-space line (`joint_path`). Where that line
sweeps through the scene and a clearance waypoint does not help (`clearance_waypoints`), the
move is planned instead between the same two configurations, under the operating joint
limits, with a validity check the caller gives (scene and self-collision at one
configuration). The path found is shortcut (OMPL's path simplification) and comes back as
its vertices, first and last the given configurations; the caller densifies it.

Deterministic: OMPL's random generator is seeded before every query, and the planner stops
on its first solution or after `max_checks` state checks, a count (wall time is only a hang
guard), so that the same query gives the same answer on any machine and under any load.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

Vector = NDArray[np.float64]

ou.setLogLevel(ou.LogLevel.LOG_WARN)


@dataclass(frozen=True)
class FreeMotionOptions:
    """The planner's settings: its budget of state checks (it stops on that count, never on
    wall time, so a query gives the same answer on any machine and under any load), a
    wall-clock hang guard [s], the RNG seed, and how finely a motion between two states is
    checked, as a fraction of the joint space's extent."""

    max_checks: int = 4000
    hang_guard_s: float = 60.0
    seed: int = 1  # OMPL refuses 0
    check_resolution: float = 0.005


def connect(
    start: Vector,
    goal: Vector,
    lower: Vector,
    upper: Vector,
    valid: Callable[[Vector], bool],
    options: FreeMotionOptions | None = None,
) -> list[Vector] | None:
    """The vertices of a collision-free joint path from `start` to `goal` (both included)
    inside [`lower`, `upper`] [rad], every configuration on it accepted by `valid`; None
    when none is found within the budget of checks (or an end itself is invalid)."""
    opts = options or FreeMotionOptions()
    start, goal = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    if not (valid(start) and valid(goal)):
        return None
    dimension = len(start)
    space = ob.RealVectorStateSpace(dimension)
    bounds = ob.RealVectorBounds(dimension)
    for j in range(dimension):
        bounds.setLow(j, float(lower[j]))
        bounds.setHigh(j, float(upper[j]))
    space.setBounds(bounds)
    information = ob.SpaceInformation(space)

    checks = 0

    def checker(state: object) -> bool:
        nonlocal checks
        checks += 1
        values = np.array([state[j] for j in range(dimension)])  # type: ignore[index]
        return bool(valid(values))

    information.setStateValidityChecker(checker)
    information.setStateValidityCheckingResolution(opts.check_resolution)
    setup = og.SimpleSetup(information)
    first, last = space.allocState(), space.allocState()
    for j in range(dimension):
        first[j] = float(start[j])
        last[j] = float(goal[j])
    setup.setStartAndGoalStates(first, last)
    setup.setPlanner(og.RRTConnect(information))
    # Reseeding per query makes each query reproducible; OMPL logs an error when the seed
    # changes after the first draw although it does reset its seed generator, so silence it.
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    ou.RNG.setSeed(opts.seed)
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    try:
        budget = ob.PlannerTerminationCondition(lambda: checks >= opts.max_checks)
        guard = ob.timedPlannerTerminationCondition(opts.hang_guard_s)
        solved = setup.solve(ob.plannerOrTerminationCondition(budget, guard))
        if not solved or not setup.haveExactSolutionPath():
            return None
        setup.simplifySolution()
        path = setup.getSolutionPath()
        vertices = [
            np.array([path.getState(k)[j] for j in range(dimension)])
            for k in range(path.getStateCount())
        ]
    finally:
        # Drop OMPL's objects (and the callback's closure) before the interpreter exits;
        # nanobind reports leaks otherwise.
        del setup, information, space, bounds, first, last, budget, guard
    vertices[0], vertices[-1] = start.copy(), goal.copy()
    return vertices
