"""The error of the scene-collision check: a robot link (or the held object) too close to an
obstacle along a joint path, with its evidence."""

from maniskill.exceptions import CompileError


class CollisionRisk(CompileError):
    """At joint-path sample `sample` (stage `stage`) of step `step`, `link` (a robot link or
    the held object) is `distance` [m] from `obstacle` (negative: overlapping), closer than
    the safety `margin` [m]; `replans` says how many clearance waypoints were tried first.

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
    ) -> None:
        self.step = step
        self.link = link
        self.obstacle = obstacle
        self.sample = sample
        self.stage = stage
        self.distance = distance
        self.margin = margin
        self.replans = replans
        after = f" after {replans} clearance replan(s)" if replans else ""
        super().__init__(
            f"collision risk in step {step}: {link} is {distance * 1000:.1f} mm from "
            f"{obstacle} (margin {margin * 1000:.1f} mm) at path sample {sample}, "
            f"stage {stage!r}{after}"
        )
