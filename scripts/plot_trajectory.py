"""Plots docs/images/trajectory.png and prints the compiler figures in docs/compiler.md.

The trajectory is a pick near the left home pose (free to a pre-grasp, a 7 cm linear
approach that closes the gripper, a 12 cm linear lift, a free move that opens it), from
home. It also times IK at FK targets of random arm configurations.
Run: python scripts/plot_trajectory.py
"""

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from maniskill.compile.ik import ArmIK
from maniskill.compile.trajectory_compiler import compile_plan
from maniskill.compile.trajectory_errors import IKFailed
from maniskill.robot.facts import ARM_SIDES
from maniskill.robot.robot_model import RobotModel, load_robot_model

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tests.compile.trajectory_fixtures import pick_place_plan  # noqa: E402


def ik_figures(model: RobotModel, spread: float, count: int = 200) -> str:
    rng = np.random.default_rng(1)
    lines = []
    for arm in ARM_SIDES:
        solver = ArmIK(model, arm)
        home = model.home[solver.indices]
        low = np.maximum(solver.lower, home - spread)
        high = np.minimum(solver.upper, home + spread)
        solved, times = 0, []
        while len(times) < count:
            q = model.home.copy()
            q[solver.indices] = rng.uniform(low, high)
            if model.self_collisions(q):
                continue
            target = model.tcp_pose(q, arm)
            start = time.perf_counter()
            try:
                solver.solve(target, 0.005, np.radians(5.0), model.home)
                solved += 1
            except IKFailed:
                pass
            times.append(time.perf_counter() - start)
        ms = np.array(times) * 1e3
        lines.append(f"{arm} arm, spread {spread} rad: {solved}/{count} solved, "
                     f"p50 {np.median(ms):.2f} ms, p99 {np.percentile(ms, 99):.2f} ms")
    return "\n".join(lines)


def main() -> None:
    model = load_robot_model()
    plan = pick_place_plan(model)
    compile_plan(model, plan, model.home)  # warm up
    start = time.perf_counter()
    compiled = compile_plan(model, plan, model.home)
    total = time.perf_counter() - start
    trajectory = compiled.trajectory
    print(f"compile (path + timing + validation): {total * 1e3:.1f} ms")
    print(f"duration {trajectory.duration:.3f} s, {trajectory.sample_count} samples, "
          f"constant-velocity {compiled.constant_velocity.duration:.3f} s "
          f"(ratio {compiled.constant_velocity.duration / trajectory.duration:.2f}), "
          f"toppra fraction {trajectory.limits.toppra_fraction:.3f}")
    print("peak |velocity| / limit:", np.round(np.abs(trajectory.velocities).max(0) / 1.5, 3))
    print("peak |acceleration| / limit:",
          np.round(np.abs(trajectory.accelerations).max(0) / 4.0, 3))
    print("events:", [(e.time, e.action) for e in trajectory.gripper_events])
    for spread in (0.8, 10.0):
        print(ik_figures(model, spread))

    figure, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    t = trajectory.times
    for j, name in enumerate(trajectory.joint_names):
        label = name.replace("left_arm_", "")
        axes[0].plot(t, trajectory.positions[:, j], label=label)
        axes[1].plot(t, trajectory.velocities[:, j], label=label)
        axes[2].plot(t, trajectory.accelerations[:, j], label=label)
    for axis, limit, unit in ((axes[1], trajectory.limits.velocity[0], "rad/s"),
                              (axes[2], trajectory.limits.acceleration[0], "rad/s²")):
        axis.axhline(limit, color="k", linestyle="--", linewidth=1)
        axis.axhline(-limit, color="k", linestyle="--", linewidth=1)
        axis.set_ylabel(f"[{unit}]")
    axes[0].set_ylabel("position [rad]")
    axes[1].set_title("velocity (dashed: operating limit)")
    axes[2].set_title("acceleration (dashed: operating limit)")
    for event in trajectory.gripper_events:
        for axis in axes:
            axis.axvline(event.time, color="grey", linestyle=":", linewidth=1)
        axes[0].annotate(f"{event.action}", (event.time, axes[0].get_ylim()[1]),
                         textcoords="offset points", xytext=(3, -12), fontsize=8)
    axes[0].set_title("Pick near home, left arm: TOPPRA at 250 Hz (dotted: gripper events)")
    axes[0].legend(ncol=6, fontsize=8, loc="lower left")
    axes[2].set_xlabel("time [s]")
    figure.tight_layout()
    out = ROOT / "docs" / "images" / "trajectory.png"
    figure.savefig(out, dpi=90)
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
