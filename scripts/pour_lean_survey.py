"""Which way should a leaning rim pinch point over the box before it tips? The survey that
docs/compiler.md ("The carry") quotes for `LEAN_BACK_DEG`.

The pour scene's cup (90 mm across) held by a rim pinch whose approach leans `--lean`
degrees off vertical, the tool at the box's centre `--height` m up, turned about the
vertical so that its lean points `back` degrees from the right arm's side (-y) toward the
robot; then tipped 110 degrees about the closing axis through the tool, in 0.05 rad steps,
each solved from the one before (the right arm, the compiler's IK, no restarts). Printed
per torso posture and `back`: the largest joint step along the tilt [rad] (the compiler
refuses a line whose step passes 0.25 rad as a branch change), `stopN` where the tilt
stops at N degrees, `noentry` where the start is not reached.

    python scripts/pour_lean_survey.py [--lean 30] [--height 0.936]     # about 10 s
"""

import sys
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.reach_survey import posture_q
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import load_robot_model

sys.path.insert(0, str(Path(__file__).parent))  # the rim pinch of the tilt survey
from pour_tilt_survey import UP, _Parser, pinch

BOX = (0.45, -0.22)  # the pour scene's box centre in base_link [m]
BACKS = (-15, -10, -5, 0, 5, 10, 15, 20)  # [deg] toward the robot from the arm's side
TILT_DEG = 110.0
STEP_RAD = 0.05


def worst_step(ik: ArmIK, q0: np.ndarray, tool: np.ndarray, back: float, lean: float) -> str:
    """The largest joint step [rad] of the tilt, or where it stops."""
    # pinch(0, ...) leans toward +y; turned by 180 - back it leans toward -y, `back` deg
    # toward -x (the robot).
    grip = pinch(0, False, 1, lean, 0.045, 0.085)
    start = Rotation.from_euler("z", 180.0 - back, degrees=True).as_matrix() @ grip.rotation
    lean_dir = np.array([*start[:2, 0], 0.0]) / np.linalg.norm(start[:2, 0])
    axis = np.array([*start[:2, 1], 0.0]) / np.linalg.norm(start[:2, 1])
    if float(np.dot(np.cross(axis, UP), lean_dir)) < 0.0:
        axis = -axis
    try:
        q = ik.solve(Pose("tcp", "base_link", tool, start), 0.002, np.radians(1.0), q0).q
    except IKFailed:
        return "noentry"
    steps = int(np.ceil(np.radians(TILT_DEG) / STEP_RAD))
    worst = 0.0
    for k in range(1, steps + 1):
        angle = np.radians(TILT_DEG) * k / steps
        turn = Rotation.from_rotvec(angle * axis).as_matrix()
        try:
            solution = ik.solve(Pose("tcp", "base_link", tool, turn @ start), 0.003,
                                np.radians(2.0), q, restarts=0, refine=True)
        except IKFailed:
            return f"stop{np.degrees(angle):.0f}"
        worst = max(worst, float(np.max(np.abs(solution.q[ik.indices] - q[ik.indices]))))
        q = solution.q
    return f"{worst:.2f}"


def main() -> None:
    parser = _Parser(description=__doc__.split("\n\n")[0])  # bad arguments exit 1
    parser.add_argument("--lean", type=float, default=30.0, help="the grasp's lean [deg]")
    parser.add_argument("--height", type=float, default=0.936,
                        help="the tool's height over the box [m, base_link z]")
    args = parser.parse_args()
    model = load_robot_model()
    ik = ArmIK(model, "right", IKOptions(restarts=8))
    tool = np.array([*BOX, args.height])
    print(f"lean {args.lean:g} deg, tool at {tool.tolist()} m; columns: back = "
          + ", ".join(f"{b:+d}" for b in BACKS) + " deg")
    for posture in model.spec.torso_postures:
        row = [worst_step(ik, posture_q(model, posture), tool, b, args.lean) for b in BACKS]
        print(f"  {posture:<8} " + "  ".join(f"{cell:>8}" for cell in row))


if __name__ == "__main__":
    main()
