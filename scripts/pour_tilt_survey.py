"""How far can the R1-Lite's wrist tip the bead cup over the brown box? The survey that
docs/compiler.md ("Pouring: what the wrist reaches") quotes.

The pour scene's cup (9 cm across) is wider than a grasp across its body allows (the
opening less its 10 mm margin), so it is held by a top-down pinch of its wall at the rim,
the closing axis radial. A pour then turns the cup about a level axis through its lip.
With the compiler's IK (5 mm, 3 deg), for each torso posture and arm:

1. **Tilt range.** The cup's centre over the box, its bottom 3 cm over the box's rim, the
   wall pinched at eight points around the rim (either twin of the tool): how far the cup
   tips, in 10-degree steps each way, about the level axis through its lip that keeps the
   pinch (the closing axis). A pour empties the cup past 90 degrees.
2. **Leaning grasps, seed by seed.** The same pinch with the approach leaning `--lean`
   degrees toward the lip (about the closing axis): on the table where the layout put the
   cup (seeds 0..16, the scene's sampler), then over the box (the cup turned about the
   vertical by any multiple of 30 degrees), then tipped `--tilt` degrees toward the lip in
   four steps, each solved from the one before.

Nothing is simulated and nothing checks collisions but the IK's self-collision check: a
configuration reached here still has to pass the compiler's scene check.

    python scripts/pour_tilt_survey.py [--lean 30] [--tilt 110]     # about 2 minutes
"""

import argparse
import itertools
import sys
from dataclasses import dataclass
from typing import NoReturn

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from maniskill.compile.ik import ArmIK, IKOptions
from maniskill.compile.reach_survey import posture_q
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.robot.pose import Pose
from maniskill.robot.robot_model import RobotModel, load_robot_model
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_layout import lay_out
from maniskill.sim.scene_spec import find_scene, load_scene_spec

Vector = NDArray[np.float64]
UP = np.array([0.0, 0.0, 1.0])
ARMS = ("right", "left")
PINCH_DEPTH_M = 0.010  # the tool point under the rim: the pads cover 30 mm of the wall
CLEARANCE_M = 0.03  # the cup's bottom over the box's rim
SEEDS = range(17)


@dataclass(frozen=True)
class Pinch:
    """A top-down pinch of the cup's wall, relative to the cup's centre on its base."""

    rotation: Vector  # the tool's, in base_link
    point: Vector  # the tool point from the cup's base centre [m]
    lip: Vector  # the pouring lip from the cup's base centre [m]
    axis: Vector  # turning about it by a positive angle tips the top toward the lip

    def turned(self, angle: float, about: Vector) -> "Pinch":
        """The same pinch with the cup turned `angle` [rad] about `about` (through its base
        centre)."""
        turn = Rotation.from_rotvec(angle * about / np.linalg.norm(about)).as_matrix()
        return Pinch(turn @ self.rotation, turn @ self.point, turn @ self.lip, turn @ self.axis)

    def other_way(self) -> "Pinch":
        """The same pinch pouring over the opposite lip."""
        lip = self.lip.copy()
        lip[:2] = -lip[:2]
        return Pinch(self.rotation, self.point, lip, -self.axis)


def pinch(at_deg: float, twin: bool, lip_side: int, lean_deg: float, radius: float,
          height: float) -> Pinch:
    """The pinch of the wall at `at_deg` around the rim (0: the point farthest from the
    robot), the lip a quarter turn away on `lip_side` (+1 counter-clockwise seen from
    above), the approach leaning `lean_deg` toward the lip."""
    radial = np.array([np.cos(np.radians(at_deg)), np.sin(np.radians(at_deg)), 0.0])
    closing = -radial if twin else radial
    down = -UP
    rotation = np.column_stack([down, closing, np.cross(down, closing)])
    toward = lip_side * np.cross(UP, radial)
    axis = np.cross(UP, toward)
    lean = Rotation.from_rotvec(-np.radians(lean_deg) * axis).as_matrix()
    wall = radius - 0.002  # the wall's middle
    return Pinch(lean @ rotation, wall * radial + (height - PINCH_DEPTH_M) * UP,
                 radius * toward + height * UP, axis)


def solve(ik: ArmIK, centre: Vector, grip: Pinch, q: Vector) -> Vector | None:
    """The arm's joints holding the cup whose base centre is `centre`, or None."""
    target = Pose("tcp", "base_link", centre + grip.point, grip.rotation)
    try:
        return ik.solve(target, 0.005, np.radians(3.0), q).q
    except IKFailed:
        return None


def tipped(ik: ArmIK, centre: Vector, grip: Pinch, q: Vector, tilt_deg: float,
           steps: int) -> tuple[float, Vector | None]:
    """How far [deg] the cup tips toward its lip (about the lip, in `steps` equal steps up
    to `tilt_deg`), each step solved from the one before; and the last joints reached."""
    lip = centre + grip.lip
    reached, last = 0.0, q
    for k in range(1, steps + 1):
        angle = np.radians(tilt_deg) * k / steps
        turn = Rotation.from_rotvec(angle * grip.axis).as_matrix()
        point = lip + turn @ (centre + grip.point - lip)
        target = Pose("tcp", "base_link", point, turn @ grip.rotation)
        try:
            last = ik.solve(target, 0.005, np.radians(3.0), last).q
        except IKFailed:
            return reached, None
        reached = tilt_deg * k / steps
    return reached, last


def tilt_ranges(model: RobotModel, iks: dict[str, ArmIK], box: Vector, radius: float,
                height: float) -> None:
    print("1. How far a top-down pinch over the box tips the cup [deg], each way about the "
          "closing axis, best pinch point:")
    print(f"   {'posture':<8} {'arm':<5}  toward the lip  away   total  (pinch at, lip side)")
    for posture in model.spec.torso_postures:
        q0 = posture_q(model, posture)
        for arm in ARMS:
            best: tuple[float, float, float, str] = (0.0, 0.0, 0.0, "none reached")
            for at, twin, side in itertools.product(range(0, 360, 45), (False, True), (1, -1)):
                grip = pinch(at, twin, side, 0.0, radius, height)
                q = solve(iks[arm], box, grip, q0)
                if q is None:
                    continue
                ahead, _ = tipped(iks[arm], box, grip, q, 130.0, 13)
                back, _ = tipped(iks[arm], box, grip.other_way(), q,
                                 130.0, 13)
                if ahead + back > best[0] + best[1]:
                    best = (ahead, back, ahead + back, f"({at} deg, {side:+d})")
            print(f"   {posture:<8} {arm:<5}  {best[0]:>14.0f} {best[1]:>6.0f} {best[2]:>7.0f}"
                  f"  {best[3]}")


class _Parser(argparse.ArgumentParser):
    """Bad arguments exit 1, as all of the project's bad input does (argparse's is 2)."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(1, f"{self.prog}: error: {message}\n")


def main() -> None:
    parser = _Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lean", type=float, default=30.0, help="the grasp's lean [deg]")
    parser.add_argument("--tilt", type=float, default=110.0, help="the pour's tilt [deg]")
    args = parser.parse_args()
    model = load_robot_model()
    library = load_object_library()
    spec = load_scene_spec(find_scene("functional_pour"))
    low, high = library.get("bead_cup").bounds()
    radius, height = float(high[0] - low[0]) / 2.0, float(high[2] - low[2])
    iks = {arm: ArmIK(model, arm, IKOptions(restarts=2)) for arm in ARMS}
    first = lay_out(spec, 0)
    box_pose = first.pose("brown_box")
    box = np.array([box_pose.x, box_pose.y,
                    first.table.height + library.get("brown_box").height + CLEARANCE_M])
    tilt_ranges(model, iks, box, radius, height)
    print(f"\n2. Leaning {args.lean:g} deg, tipped {args.tilt:g} deg, seed by seed "
          f"(cup {2000 * radius:.0f} mm across, {1000 * height:.0f} mm tall):")
    wins = 0
    for seed in SEEDS:
        layout = lay_out(spec, seed)
        cup = layout.pose("bead_cup")
        table = np.array([cup.x, cup.y, layout.table.height])
        found = "none"
        for posture in model.spec.torso_postures:
            q0 = posture_q(model, posture)
            for arm, at, twin, side in itertools.product(ARMS, range(0, 360, 30),
                                                         (False, True), (1, -1)):
                grip = pinch(at, twin, side, args.lean, radius, height)
                q = solve(iks[arm], table, grip, q0)
                if q is None:
                    continue
                for turn in range(0, 360, 30):
                    carried = grip.turned(np.radians(turn), UP)
                    qa = solve(iks[arm], box, carried, q)
                    if qa is None:
                        continue
                    reached, _ = tipped(iks[arm], box, carried, qa, args.tilt, 4)
                    if reached >= args.tilt:
                        found = (f"{posture}, {arm} arm, pinch at {at} deg, lip {side:+d}, "
                                 f"turned {turn} deg over the box")
                        break
                if found != "none":
                    break
            if found != "none":
                break
        wins += found != "none"
        print(f"   seed {seed:>2}: cup at ({cup.x:.3f}, {cup.y:.3f}) m: {found}")
    print(f"   {wins} of {len(SEEDS)} seeds")


if __name__ == "__main__":
    main()
