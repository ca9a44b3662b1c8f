"""Resolves every shipped artifact's contract keypoints on the suites' scenes (oracle
clouds, layout seeds 0 and 1) and prints how many resolved, fell back or were refused, with
the time per step: the figures of docs/perception.md.

Run: .venv/bin/python scripts/resolve_shipped_keypoints.py
"""

import collections
import statistics
import time
from pathlib import Path

from maniskill.artifacts.yaml_io import read_yaml
from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.perception.keypoint_resolver import KeypointResolver, KeypointUnresolved
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.objects.object_library import load_object_library
from maniskill.sim.scene_builder import BuiltScene, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

ROOT = Path(__file__).resolve().parents[1]
SEEDS = (0, 1)


def main() -> None:
    objects = load_object_library()
    scene_of: dict[str, str] = {}
    for task in load_suite_tasks():
        for placed in load_scene_spec(find_scene(task.scene), objects).objects:
            scene_of.setdefault(placed.id, task.scene)
    resolver = KeypointResolver()
    built: dict[tuple[str, int], BuiltScene] = {}
    counts: collections.Counter[str] = collections.Counter()
    refused: collections.Counter[str] = collections.Counter()
    seconds: list[float] = []
    for path in sorted((ROOT / "skills" / "filled").rglob("*.yaml")):
        document = read_yaml(path)
        metadata, contract = document["metadata"], document["spec"]["contract"]
        held, target = metadata["object"], metadata.get("target")
        ids = {"held": held.replace(" ", "_"), "target": target and target.replace(" ", "_")}
        if ids["held"] not in scene_of:
            counts["object in no suite scene"] += 1
            continue
        for seed in SEEDS:
            key = (scene_of[ids["held"]], seed)
            if key not in built:
                built[key] = build_scene(load_scene_spec(find_scene(key[0]), objects), seed,
                                         objects)
            scene = built[key]
            present = {i.id: i for i in scene.instances}
            if any(i and i not in present for i in ids.values()):
                counts["target in another scene"] += 1
                continue
            clouds = {r: sample_cloud(scene, present[i]) for r, i in ids.items() if i}
            names = {"held": [held], "target": [target] if target else []}
            started = time.perf_counter()
            try:
                resolved = resolver.resolve(contract["keypoints"], clouds, names, target)
            except KeypointUnresolved as error:
                counts["refused"] += 1
                refused[f"{held}: {error}"] += 1
                continue
            seconds.append(time.perf_counter() - started)
            counts["resolved"] += 1
            counts["with a fallback"] += any(r.evidence.fell_back for r in resolved)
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
