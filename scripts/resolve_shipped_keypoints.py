"""Resolves every shipped artifact's contract keypoints on the suites' scenes (oracle
clouds, layout seeds 0 and 1), each checked against its contract's normal constraint as the
oracle grounder does, and prints how many resolved, fell back, took a later candidate or were
refused, with the time per step: the figures of docs/perception.md. With
`--estimate-normals` the clouds' exact normals are dropped and estimated (open3d) instead.

Run: .venv/bin/python scripts/resolve_shipped_keypoints.py [--estimate-normals]
"""

import argparse
import collections
import statistics
import time
from pathlib import Path

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_records import KeypointUnresolved
from maniskill.perception.keypoint_resolver import KeypointResolver
from maniskill.perception.normal_constraint import NormalConstraint
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

ROOT = Path(__file__).resolve().parents[1]
SEEDS = (0, 1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--estimate-normals", action="store_true",
                        help="drop the exact normals and estimate them from the points")
    estimate = parser.parse_args().estimate_normals
    objects = load_object_library()
    scene_of: dict[str, str] = {}
    for task in load_suite_tasks():
        for placed in load_scene_spec(find_scene(task.scene), objects).objects:
            scene_of.setdefault(placed.id, task.scene)
    resolver = KeypointResolver(estimate_normals=estimate)
    built: dict[tuple[str, int], BuiltScene] = {}
    counts: collections.Counter[str] = collections.Counter()
    refused: collections.Counter[str] = collections.Counter()
    seconds: list[float] = []
    for path in sorted((ROOT / "skills" / "filled").rglob("*.yaml")):
        document = read_yaml(path)
        metadata, contract = document["metadata"], document["spec"]["contract"]
        held, target = metadata["object"], metadata.get("target")
        ids = {"held": held.replace(" ", "_"), "target": target and target.replace(" ", "_")}
        roles = {entry["role"] for entry in contract["keypoints"].values()}
        if roles == {"target"} and target is None:
            # Press(target) acts on its target, filled as its object.
            ids = {"held": None, "target": ids["held"]}
            held, target = "", held
        acted_on = ids["held"] or ids["target"]
        if acted_on not in scene_of:
            counts["object in no suite scene"] += 1
            continue
        for seed in SEEDS:
            key = (scene_of[acted_on], seed)
            if key not in built:
                built[key] = build_scene(load_scene_spec(find_scene(key[0]), objects), seed,
                                         objects)
            scene = built[key]
            present = {i.id: i for i in scene.instances}
            if any(i and i not in present for i in ids.values()):
                counts["target in another scene"] += 1
                continue
            clouds = {r: sample_cloud(scene, present[i]) for r, i in ids.items() if i}
            if estimate:
                clouds = {r: ColouredCloud(c.name, c.points, 0.0 * c.normals, c.colours)
                          for r, c in clouds.items()}
            names = {"held": [held] if held else [], "target": [target] if target else []}
            started = time.perf_counter()
            try:
                resolved = resolver.resolve(contract["keypoints"], clouds, names, target,
                                            NormalConstraint.from_contract(contract))
            except KeypointUnresolved as error:
                counts["refused"] += 1
                refused[f"{held}: {error}"] += 1
                continue
            seconds.append(time.perf_counter() - started)
            counts["resolved"] += 1
            counts["with a fallback"] += any(r.evidence.fell_back for r in resolved)
            counts["with a later candidate"] += any(r.evidence.rejected for r in resolved)
    for name, count in counts.items():
        print(f"{name}: {count}")
    for why, count in refused.most_common():
        print(f"  refused {count}x: {why}")
    ordered = sorted(seconds)
    p95 = ordered[int(0.95 * (len(ordered) - 1))]
    print(f"time per step: p50 {1000 * statistics.median(ordered):.1f} ms, "
          f"p95 {1000 * p95:.1f} ms over {len(ordered)} steps")


if __name__ == "__main__":
    main()
