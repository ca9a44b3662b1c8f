"""RRT-Connect free moves through OMPL: found around an obstacle, within the bounds,
reproducible, and None where no path can exist."""

import itertools

import numpy as np

from maniskill.compile.free_motion import FreeMotionOptions, connect

LOWER, UPPER = np.full(6, -3.0), np.full(6, 3.0)
START = np.array([-2.0, 0.0, 0.0, 0.0, 0.0, 0.0])
GOAL = np.array([2.0, 0.0, 0.0, 0.0, 0.0, 0.0])


def outside_the_wall(q: np.ndarray) -> bool:
    """A slab |x| < 0.5 that is free only where |y| > 1: the straight line is blocked."""
    return abs(q[0]) >= 0.5 or abs(q[1]) > 1.0


def test_a_path_goes_around_the_wall_inside_the_bounds() -> None:
    path = connect(START, GOAL, LOWER, UPPER, outside_the_wall)
    assert path is not None
    np.testing.assert_array_equal(path[0], START)
    np.testing.assert_array_equal(path[-1], GOAL)
    for q in path:
        assert outside_the_wall(q) and np.all(q >= LOWER) and np.all(q <= UPPER)
    # Every straight piece between vertices stays outside the wall too (checked densely).
    for a, b in itertools.pairwise(path):
        for t in np.linspace(0.0, 1.0, 200):
            assert outside_the_wall(a + t * (b - a))


def test_the_same_query_gives_the_same_path() -> None:
    a = connect(START, GOAL, LOWER, UPPER, outside_the_wall)
    c = connect(START, GOAL, LOWER, UPPER, outside_the_wall)
    assert a is not None and c is not None
    assert len(a) == len(c) and all(np.array_equal(x, y) for x, y in zip(a, c, strict=True))


def test_no_path_when_an_end_is_invalid_or_the_way_is_shut() -> None:
    assert connect(START, np.zeros(6), LOWER, UPPER, outside_the_wall) is None
    shut = FreeMotionOptions(max_checks=300)
    assert connect(START, GOAL, LOWER, UPPER, lambda q: abs(q[0]) >= 0.5, shut) is None


def test_a_search_stops_on_its_count_of_checks_not_on_the_clock() -> None:
    def counted() -> int:
        calls = 0

        def wall(q: np.ndarray) -> bool:
            nonlocal calls
            calls += 1
            return abs(q[0]) >= 0.5

        assert connect(START, GOAL, LOWER, UPPER, wall, FreeMotionOptions(max_checks=300)) is None
        return calls

    first, again = counted(), counted()
    # The two end checks, then the budget (a motion's last check may finish past it).
    assert first == again and 300 <= first <= 300 + 2 + 200
