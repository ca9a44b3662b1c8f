"""Where the R1-Lite reaches a level tool (a side grasp), by IK on the robot model; the
figures docs/robot.md quotes ("A level tool ...").

1. The left arm with the torso at home: a level tool pointing across the body (its
   approach perpendicular to the line from the robot, away from the shoulder), on a grid
   of positions at three heights ("#": both twins reached, "." neither).
2. The same arm, a level tool pointing forward (+x), by height.
3. Torso configurations (knee, hip, waist on a grid): how many of 18 top-down grasps on
   the table and of 16 forward side grasps the left arm reaches from each.

    python scripts/side_grasp_reach.py      # about 25 s
"""

import itertools

import numpy as np

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model

Vector = np.ndarray


def frame(approach: Vector, closing: Vector) -> Vector:
    """The tool rotation with x along `approach` and y along `closing` (made orthogonal)."""
    x = approach / np.linalg.norm(approach)
    y = closing - x * np.dot(x, closing)
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def reaches(ik: ArmIK, q0: Vector, position: list[float], rotation: Vector) -> bool:
    try:
        ik.solve(Pose("tcp", "base_link", np.array(position), rotation), 0.004, 0.05, q0)
    except IKFailed:
        return False
    return True


def across_the_body(model: RobotModel) -> None:
    q0 = model.configuration()
    ik = ArmIK(model, "left", IKOptions(restarts=12))
    shoulder = model.frame_pose(q0, "left_arm_link1").position
    ys = np.arange(-0.30, 0.25, 0.05)
    print("1. left arm, level tool across the body; columns y =", " ".join(f"{y:+.2f}" for y in ys))
    for z in (0.78, 0.82, 0.90):
        for x in np.arange(0.30, 0.66, 0.05):
            row = ""
            for y in ys:
                radial = np.array([x, y, 0.0]) / np.hypot(x, y)
                approach = np.array([x - shoulder[0], y - shoulder[1], 0.0])
                approach -= np.dot(approach, radial) * radial
                cell = "".join(
                    "#" if reaches(ik, q0, [x, y, z], frame(approach, sign * radial)) else "."
                    for sign in (1.0, -1.0)
                )
                row += f"   {cell}"
            print(f"  z {z:.2f} x {x:.2f}{row}")


def forward(model: RobotModel) -> None:
    q0 = model.configuration()
    ik = ArmIK(model, "left", IKOptions(restarts=20, check_self_collision=False))
    approach = np.array([1.0, 0.0, 0.0])
    rotation = frame(approach, np.cross([0.0, 0.0, 1.0], approach))
    print("2. left arm, level tool pointing forward; reached of x 0.3-0.7 x y -0.1-0.5:")
    for z in (0.80, 0.90, 1.00, 1.10, 1.20):
        hits = sum(
            reaches(ik, q0, [x, y, z], rotation)
            for x in (0.3, 0.4, 0.5, 0.6, 0.7)
            for y in (-0.1, 0.1, 0.3, 0.5)
        )
        print(f"  z {z:.2f}: {hits} of 20")


def torso_scan(model: RobotModel) -> None:
    ik = ArmIK(model, "left", IKOptions(restarts=10))
    down = [
        Pose("tcp", "base_link", np.array([x, y, 0.77]), frame(np.array([0.0, 0.0, -1.0]), c))
        for x in (0.32, 0.42, 0.55)
        for y in (0.0, 0.15, 0.35)
        for c in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    ]
    side = []
    for x, y, z in itertools.product((0.38, 0.5), (0.05, 0.25), (0.80, 0.86)):
        for approach in (np.array([x, y - 0.335, 0.0]), np.array([x, y, 0.0])):
            side.append(
                Pose(
                    "tcp",
                    "base_link",
                    np.array([x, y, z]),
                    frame(approach, np.array([0.0, 0.0, 1.0])),
                )
            )
    grid = [
        (j1, j2, j3)
        for j1, j2, j3 in itertools.product(
            (-0.4, -0.2, 0.0), (0.0, 0.2, 0.4, 0.6, 0.8), (-0.8, -0.6, -0.4, -0.2, 0.0)
        )
    ]
    for j1, j2, lean in itertools.product(
        (-0.6, -0.9, -1.2), (0.8, 1.2, 1.6, 2.0), (0.0, 0.3, 0.6, 0.9)
    ):
        j3 = j1 + j2 - lean
        if abs(j3) <= 1.5 and j1 + j2 >= -0.3:
            grid.append((j1, j2, j3))
    results = []
    for torso in grid:
        q0 = model.configuration()
        for joint, value in zip(model.group("torso"), torso, strict=True):
            q0[model.index(joint)] = value
        if model.frame_pose(q0, "left_arm_link1").position[0] > 0.3:
            continue  # shoulders past the table's near edge
        hits = (sum(_reached(ik, q0, p) for p in down), sum(_reached(ik, q0, p) for p in side))
        results.append((torso, hits))
    print(f"3. {len(results)} torso configurations (knee, hip, waist):")
    best_side = max(results, key=lambda r: (r[1][1], r[1][0]))
    best_both = max(results, key=lambda r: (min(r[1][0] / 18, r[1][1] / 16), r[1][0]))
    for label, (torso, (d, s)) in (("most side grasps", best_side), ("best of both", best_both)):
        print(f"  {label}: {tuple(round(v, 2) for v in torso)}: top-down {d}/18, side {s}/16")
    most = max((s for _, (d, s) in results if d >= 16), default=0)
    print(f"  with 16 or more top-down: side grasps at most {most}/16")


def _reached(ik: ArmIK, q0: Vector, pose: Pose) -> bool:
    try:
        ik.solve(pose, 0.004, 0.05, q0)
    except IKFailed:
        return False
    return True


def main() -> None:
    model = load_robot_model()
    across_the_body(model)
    forward(model)
    torso_scan(model)


if __name__ == "__main__":
    main()
