"""Draws the shipped reach map (robots/r1lite/reach_map.yaml) as docs/images/robot/reach_map.png.

    python scripts/plot_reach_map.py [OUT.png]

One panel per torso posture and reach kind (top-down at grasp height, top-down at carry
height, level side grasps); each node coloured by which arms reach it at every surveyed
tool yaw: left, right, both or neither. Seen from above, the robot at the bottom.
"""

import sys
from pathlib import Path

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from maniskill.sim.reach_map import REACH_KINDS, default_reach_map

_TITLES = {"top_down": "top-down, grasp height", "carry": "top-down, carry height",
           "side": "level side grasp"}


def main() -> int:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("docs/images/robot/reach_map.png")
    reach = default_reach_map()
    grid, s = reach.grid, reach.settings
    heights = {"top_down": s.grasp_height, "carry": s.carry_height, "side": s.side_height}
    figure = Figure(figsize=(10, 8.6), layout="constrained")
    axes = figure.subplots(len(reach.postures), len(REACH_KINDS), sharex=True, sharey=True)
    colours = ListedColormap(["#eeeeee", "#4c72b0", "#dd8452", "#55a868"])
    ys = grid.y0 + grid.cell * np.arange(grid.ny)
    xs = grid.x0 + grid.cell * np.arange(grid.nx)
    for row, posture in enumerate(reach.postures):
        for col, kind in enumerate(REACH_KINDS):
            full = reach.full(kind)
            left = reach.counts[(posture, "left", kind)] >= full
            right = reach.counts[(posture, "right", kind)] >= full
            code = left * 1 + right * 2
            ax = axes[row][col]
            # Seen from above with the robot at the bottom: y (left) to the left.
            ax.pcolormesh(-ys, xs, code, cmap=colours, vmin=0, vmax=3, shading="nearest")
            ax.set_aspect("equal")
            ax.set_title(f"{posture}: {_TITLES[kind]} ({100 * heights[kind]:.0f} cm)",
                         fontsize=9)
            if col == 0:
                ax.set_ylabel("x forward [m]")
            if row == len(reach.postures) - 1:
                ax.set_xlabel("y [m] (left is left)")
                ax.set_xticks([-0.4, -0.2, 0.0, 0.2, 0.4], ["0.4", "0.2", "0", "-0.2", "-0.4"])
    figure.suptitle("R1-Lite reach over the table per torso posture (blue: left arm, orange: "
                    "right, green: both)", fontsize=11)
    out.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(out, dpi=80)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
