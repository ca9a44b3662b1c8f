"""The configurations a segment of a joint path passes through as executed: samples of the
curve the timing moves it along (`timing.timing_curve`), for the scene check.

The timing does not follow the straight joint-space pieces between a segment's waypoints:
it moves along the clamped cubic spline through them, which meets every waypoint but can
bulge off the pieces in between (most where a free move turns into a straight-line stage
without stopping, up to 22 mrad and 6 mm at a link in the shipped tasks). Every timed sample
lies on that curve, whatever the speed, so checking the curve densely checks the timed
trajectory. Samples lie at most `max_joint_step` [rad] of joint travel apart along the curve
and at most `max_tool_step` [m] of tool travel, the tool's travel along a piece estimated
as its chord's times the curve's joint length over the chord's.
"""

import numpy as np
from numpy.typing import NDArray

from maniskill.compile.joint_path import JointSegment
from maniskill.compile.timing import timing_curve

Vector = NDArray[np.float64]

#: How many times a piece's sample count is refined when the curve's samples come out too
#: far apart (each time by the excess measured).
REFINEMENTS = 3


def executed_samples(
    segment: JointSegment, max_tool_step: float, max_joint_step: float
) -> tuple[Vector, NDArray[np.intp]]:
    """The arm's joints [rad] (n x J) along the timing curve of `segment`, its first
    waypoint left out and its last included, and for each sample the index of the waypoint
    it moves towards (its stage is that waypoint's)."""
    points = np.asarray(segment.waypoints, dtype=float)
    if len(points) < 2:
        return np.zeros((0, points.shape[1])), np.zeros(0, dtype=np.intp)
    curve = timing_curve(points)
    chord = np.linalg.norm(np.diff(points, axis=0), axis=1)
    travel = np.linalg.norm(np.diff(segment.tool_positions, axis=0), axis=1)
    turn = np.max(np.abs(np.diff(points, axis=0)), axis=1)
    counts = np.maximum(
        1, np.ceil(np.maximum(travel / max_tool_step, turn / max_joint_step))
    ).astype(np.intp)
    for _ in range(REFINEMENTS + 1):
        toward = np.repeat(np.arange(1, len(points), dtype=np.intp), counts)
        start = np.repeat(np.cumsum(counts) - counts, counts)
        fraction = (np.arange(len(toward)) - start + 1) / counts[toward - 1]
        low, high = curve.knots[toward - 1], curve.knots[toward]
        samples = curve.at(low + (high - low) * fraction)
        steps = np.diff(np.vstack([points[:1], samples]), axis=0)
        joint = np.zeros(len(counts))
        np.maximum.at(joint, toward - 1, np.max(np.abs(steps), axis=1))
        length = np.zeros(len(counts))
        np.add.at(length, toward - 1, np.linalg.norm(steps, axis=1))
        stretch = np.divide(length, chord, out=np.ones_like(length), where=chord > 1e-12)
        tool = travel * np.maximum(stretch, 1.0) / counts
        excess = np.maximum(joint / max_joint_step, tool / max_tool_step)
        if np.all(excess <= 1.0 + 1e-9):
            break
        counts = np.where(excess > 1.0 + 1e-9, np.ceil(counts * excess), counts).astype(np.intp)
    return samples, toward
