"""How many top-down tool positions over the table each of robot.yaml's torso postures
reaches, by height: the table docs/robot.md quotes ("Why `tall`").

For x 0.30..0.70 m (5 cm apart) and y -0.35..0.35 m (7 cm apart), 99 points, the arm on the
point's side solves a top-down tool (any turn about the vertical) within 5 mm and 5 deg,
from home's arm joints with the torso at the posture, 3 restarts.

    python scripts/posture_reach_table.py      # about 2 minutes
"""

import numpy as np

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model

HEIGHTS_M = (0.80, 0.95, 1.05)
#: A top-down tool: approach (x) down, closing axis (y) along base_link's y.
TOP_DOWN = np.column_stack([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


def reached(model: RobotModel, torso: tuple[float, ...], z: float) -> int:
    """How many of the 99 points at height `z` [m] the arm on their side reaches."""
    q = model.home.copy()
    q[list(model.group_indices("torso"))] = torso
    solvers = {arm: ArmIK(model, arm, IKOptions(restarts=3)) for arm in ("left", "right")}
    count = 0
    for x in np.arange(0.30, 0.71, 0.05):
        for y in np.arange(-0.35, 0.36, 0.07):
            arm = "left" if y >= 0.0 else "right"
            try:
                solvers[arm].solve(Pose("tcp", "base_link", np.array([x, y, z]), TOP_DOWN),
                                   0.005, np.radians(5.0), q, yaw_tolerance=np.radians(90.0))
            except IKFailed:
                continue
            count += 1
    return count


def main() -> None:
    model = load_robot_model()
    postures = model.spec.torso_postures
    print("| z [m] | " + " | ".join(postures) + " |")
    print("| ---: | " + " | ".join("---:" for _ in postures) + " |")
    for z in HEIGHTS_M:
        counts = [reached(model, values, z) for values in postures.values()]
        print(f"| {z:.2f} | " + " | ".join(str(c) for c in counts) + " |")


if __name__ == "__main__":
    main()
