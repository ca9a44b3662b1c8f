"""Test aids for the control tests: a quintic joint path and a small damped-least-squares
solve for a tool-centre point pose (a test aid, not the compiler's IK)."""

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from maniskill.robot import JointTrajectory, RobotModel

Vector = NDArray[np.float64]


def quintic_duration(model: RobotModel, joints: Sequence[str], start: Vector,
                     goal: Vector) -> float:
    """The shortest duration [s] of a rest-to-rest quintic from `start` to `goal` within
    every joint's operating velocity and acceleration (peak |v| = 1.875 Δ/T, |a| = 5.774 Δ/T²)."""
    duration = 0.0
    for joint, delta in zip(joints, np.abs(goal - start), strict=True):
        duration = max(duration, 1.875 * delta / model.operating_velocity(joint),
                       float(np.sqrt(5.7735 * delta / model.operating_acceleration(joint))))
    return duration


def quintic(joints: Sequence[str], start: Vector, goal: Vector, duration: float,
            samples: int = 41) -> JointTrajectory:
    """The rest-to-rest quintic (zero velocity and acceleration at both ends) from `start`
    to `goal` [rad] over `duration` [s], sampled at `samples` times."""
    times = np.linspace(0.0, duration, samples)
    s = times / duration
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    rate = (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
    delta = goal - start
    return JointTrajectory(tuple(joints), times, start + np.outer(shape, delta),
                           np.outer(rate, delta))


def solve_tcp(model: RobotModel, q: Vector, side: str, position: Vector,
              rotation: Vector, iterations: int = 20) -> Vector:
    """`q` with the `side` arm's joints moved (damped least squares on the tool-centre
    point's Jacobian, clamped to the operating limits) so the tool-centre point reaches
    `position` [m] with `rotation` (base_link); fails the test if it does not converge."""
    q = np.array(q, dtype=float)
    arm = model.group(f"{side}_arm")
    columns = list(model.group_indices(f"{side}_arm"))
    limits = np.array([model.operating_position_limits(joint) for joint in arm])
    frame = model.spec.gripper(side).tcp.name
    error = np.full(6, np.inf)
    for _ in range(iterations):
        pose = model.frame_pose(q, frame)
        error = np.concatenate([position - pose.position,
                                Rotation.from_matrix(rotation @ pose.rotation.T).as_rotvec()])
        if np.linalg.norm(error) < 1e-9:
            break
        jacobian = model.frame_jacobian(q, frame)[:, columns]
        step = jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + 1e-6 * np.eye(6), error)
        q[columns] = np.clip(q[columns] + step, limits[:, 0], limits[:, 1])
    assert np.linalg.norm(error) < 1e-6, f"no configuration reaches {position}: {error}"
    return q
