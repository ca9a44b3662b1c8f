"""Renders docs/images/scene_*.png: one picture per object group and of the default scene.

For each group's scene it picks, among seeds 0..99, the layout whose objects (the target
box aside) lie farthest from the two home grippers, so little hides under a wrist, then
renders it 480x360.
Run: MUJOCO_GL=egl python scripts/render_scene_images.py
"""

import math
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from maniskill.sim.png_image import write_png
from maniskill.sim.scene_builder import build_scene
from maniskill.sim.scene_layout import lay_out
from maniskill.sim.scene_render import VIEWS, render_overview
from maniskill.sim.scene_spec import SceneSpec, find_scene, load_scene_spec

GRIPPERS = ((0.45, 0.20), (0.45, -0.20))
OUT = Path(__file__).resolve().parent.parent / "docs" / "images"


def clearest_seed(spec: SceneSpec) -> int:
    def clearance(seed: int) -> float:
        layout = lay_out(spec, seed)
        return min(math.hypot(p.x - gx, p.y - gy) for p in layout.poses
                   if p.object != "brown_box" for gx, gy in GRIPPERS)
    return max(range(100), key=clearance)


def main() -> int:
    jobs = [(f"pick_place_{g}", "close") for g in
            ("bottle_cup", "pen", "cable_towel", "bowl", "toy", "tool", "cone", "lego")]
    jobs += [("tabletop", "overview"), ("long_horizon_task_c", "close")]
    for name, view in jobs:
        spec = load_scene_spec(find_scene(name))
        seed = clearest_seed(spec)
        scene = build_scene(spec, seed)
        scene.settle(0.5)
        path = OUT / f"scene_{name}.png"
        write_png(path, render_overview(scene, 480, 360, VIEWS[view]))
        print(f"{path.name}: seed {seed}, {path.stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
