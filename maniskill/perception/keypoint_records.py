"""What the keypoint resolver gives and raises: a resolved keypoint with its evidence (the
description's terms, each narrowing step and the points it left, any fallback, the normal
check), and `KeypointUnresolved` where no point of the cloud answers.
"""

from dataclasses import dataclass

from maniskill.compile.grounded_step import GroundedKeypoint


class KeypointUnresolved(Exception):
    """A keypoint no point of the cloud answers (`label`, `why`); the grounder turns it into
    GroundingFailed with the step."""

    def __init__(self, label: str, why: str) -> None:
        self.label, self.why = label, why
        super().__init__(f"keypoint {label}: {why}")


@dataclass(frozen=True)
class KeypointEvidence:
    """How a keypoint was found: the description's terms used, what narrowed the points
    (step, points left), warnings (a part dropped: a fallback), the chosen point's normal
    angle [deg] under the step's normal constraint (None: not checked) and how many
    better-ranked candidates were `rejected` because their normal failed it."""

    label: str
    terms: tuple[str, ...]
    steps: tuple[tuple[str, int], ...]
    warnings: tuple[str, ...] = ()
    normal_angle_deg: float | None = None
    rejected: int = 0

    @property
    def fell_back(self) -> bool:
        """Some part of the description could not be found and was dropped."""
        return bool(self.warnings)


@dataclass(frozen=True)
class ResolvedKeypoint:
    """A keypoint with its evidence."""

    keypoint: GroundedKeypoint
    evidence: KeypointEvidence
