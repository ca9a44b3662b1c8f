"""The error of the scene-collision check: a robot link (or the held object) too close to an
obstacle along a joint path, with its evidence."""

from collections.abc import Callable

from maniskill.exceptions import CompileError


class CollisionRisk(CompileError):
    """At joint-path sample `sample` (stage `stage`) of step `step`, `link` (a robot link or
    the held object) is `distance` [m] from `obstacle` (negative: overlapping), closer than
    the safety `margin` [m]; `replans` says how many clearance waypoints were tried first.
    `time_s` is when the step's timed trajectory would get there [s] (None: not known),
    worked out by `when` the first time it is asked for (the message asks): timing a path
    costs more than finding the collision, and most collisions met while choosing an arm
    are never shown.

    Exit code 2: the input was valid, the motion is not safe in this scene.
    """

    exit_code = 2

    def __init__(
        self,
        step: int,
        link: str,
        obstacle: str,
        sample: int,
        stage: str,
        distance: float,
        margin: float,
        replans: int = 0,
        when: Callable[[], float | None] | None = None,
    ) -> None:
        self.step = step
        self.link = link
        self.obstacle = obstacle
        self.sample = sample
        self.stage = stage
        self.distance = distance
        self.margin = margin
        self.replans = replans
        self._when = when
        self._time: tuple[float | None] | None = None
        super().__init__(self._message(None))

    @property
    def time_s(self) -> float | None:
        """When the timed trajectory would reach the collision [s], or None."""
        if self._time is None:
            self._time = (self._when() if self._when is not None else None,)
        return self._time[0]

    def _message(self, time_s: float | None) -> str:
        after = f" after {self.replans} clearance replan(s)" if self.replans else ""
        at = f" (t = {time_s:.3f} s)" if time_s is not None else ""
        return (
            f"collision risk in step {self.step}: {self.link} is {self.distance * 1000:.1f} mm "
            f"from {self.obstacle} (margin {self.margin * 1000:.1f} mm) at path sample "
            f"{self.sample}{at}, stage {self.stage!r}{after}"
        )

    def __str__(self) -> str:
        return self._message(self.time_s)
