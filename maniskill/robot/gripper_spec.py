"""A parallel-jaw gripper and its three equivalent commands: opening, finger joints, stroke.

opening [m] = finger_joint1 - finger_joint2 (the gap between the pads' inner faces, which
touch at 0); each finger moves half of it (finger 1 to +opening/2, finger 2 to
-opening/2); the robot's stroke command is linear in the opening, 0 closed, 100 open.
"""

from dataclasses import dataclass

from maniskill.robot.frame_offset import FrameOffset


@dataclass(frozen=True)
class GripperSpec:
    """One gripper: `side`, its joint `group`, `link`, finger joints, its contact frames
(`tcp`: the pads' centres; `fingertips`: the pads' far ends, on the approach axis) and
ranges.

    `opening_range` [m] and `stroke_range` (robot command units) are the (closed, open)
    ends of the linear map between the two.
    """

    side: str
    group: str
    link: str
    fingers: tuple[str, str]
    tcp: FrameOffset
    opening_range: tuple[float, float]
    stroke_range: tuple[float, float]
    fingertips: FrameOffset

    @property
    def contact_frames(self) -> tuple[FrameOffset, FrameOffset]:
        """The frames a stage may place (`tcp`, then `fingertips`)."""
        return self.tcp, self.fingertips

    @property
    def max_opening(self) -> float:
        """The fully open gap [m]."""
        return self.opening_range[1]

    def clamp_opening(self, opening: float) -> float:
        """`opening` [m] clamped into the gripper's range."""
        low, high = self.opening_range
        return min(max(opening, low), high)

    def finger_positions(self, opening: float) -> tuple[float, float]:
        """The finger joint positions [m] for `opening` [m] (clamped into range)."""
        half = self.clamp_opening(opening) / 2.0
        return half, -half

    def opening(self, finger1: float, finger2: float) -> float:
        """The opening [m] that finger joint positions [m] give."""
        return finger1 - finger2

    def stroke(self, opening: float) -> float:
        """The robot's stroke command (0 closed .. 100 open) for `opening` [m] (clamped)."""
        (o0, o1), (s0, s1) = self.opening_range, self.stroke_range
        return s0 + (self.clamp_opening(opening) - o0) * (s1 - s0) / (o1 - o0)

    def opening_for_stroke(self, stroke: float) -> float:
        """The opening [m] a stroke command gives (the stroke clamped into its range)."""
        (o0, o1), (s0, s1) = self.opening_range, self.stroke_range
        clamped = min(max(stroke, min(s0, s1)), max(s0, s1))
        return o0 + (clamped - s0) * (o1 - o0) / (s1 - s0)
