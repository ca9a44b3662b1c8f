"""Renders docs/images/scene_*.png: one picture per object group, of the default scene and
of each functional scene, and docs/images/fixture_*.png: a close look at each fixture.

For each group's scene it picks, among seeds 0..99, the layout whose objects (the target
box aside) lie farthest from the two home grippers, so little hides under a wrist, then
renders it 480x360; a fixture's picture looks at it from 45 cm.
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
from maniskill.sim.scene_render import VIEWS, OverviewCamera, render_overview
from maniskill.sim.scene_spec import SceneSpec, find_scene, load_scene_spec

GRIPPERS = ((0.45, 0.20), (0.45, -0.20))
#: (scene, fixture id, camera distance [m], elevation [deg]) of each fixture's picture.
FIXTURES = (("functional_unscrew", "screw_bottle", 0.4, -35.0),
            ("functional_press", "push_button", 0.35, -45.0),
            ("functional_pour", "bead_cup", 0.4, -65.0),
            ("functional_fold", "fold_towel", 0.6, -55.0))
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
    jobs += [(name, "close") for name, _, _, _ in FIXTURES]
    for name, view in jobs:
        spec = load_scene_spec(find_scene(name))
        seed = clearest_seed(spec)
        scene = build_scene(spec, seed)
        scene.settle(0.5)
        path = OUT / f"scene_{name}.png"
        write_png(path, render_overview(scene, 480, 360, VIEWS[view]))
        print(f"{path.name}: seed {seed}, {path.stat().st_size} bytes")
    for name, fixture, distance, elevation in FIXTURES:
        spec = load_scene_spec(find_scene(name))
        seed = clearest_seed(spec)
        scene = build_scene(spec, seed)
        scene.settle(0.5)
        pose = scene.layout.pose(fixture)
        camera = OverviewCamera(lookat=(pose.x, pose.y, 0.78), distance=distance,
                                azimuth=200.0, elevation=elevation)
        path = OUT / f"fixture_{fixture}.png"
        write_png(path, render_overview(scene, 480, 360, camera))
        print(f"{path.name}: seed {seed}, {path.stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
