"""`msf bench ground`: the keypoint resolver on the oracle's exact clouds, against reference
keypoints written from the object library's part geometry (`ground_reference`).

Every shipped artifact (skills/filled/) is matched to the suite steps it was filled for
(the same fill requests `scripts/fill_paper_artifacts.py` makes, so the file names agree),
and resolved on each of those steps' scenes at layout seeds 0..n-1 (the scenes' own
samplers), with the step's held and target objects' clouds (`sim/geom_cloud.sample_cloud`).
Reported: the (artifact, layout) pairs, resolved / refused (reasons counted) / with a
fallback; per keypoint the distance [mm] to its reference (a refused keypoint is a miss,
counted apart), the angle [deg] between the normals, the keypoints the reference cannot
define and why; the time per step [ms]; the targets met or missed.
"""

import re
import statistics
import time
from collections import Counter
from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from maniskill.artifacts.ablations import FILLED_ABLATIONS
from maniskill.artifacts.yaml_io import read_yaml
from maniskill.bench.ground_reference import (
    ReferencePoint,
    ReferenceUndefined,
    find_rule,
    load_reference_rules,
    reference_point,
)
from maniskill.eval.suite_tasks import load_suite_tasks
from maniskill.execute.object_names import SceneObjects
from maniskill.fill.filler import request_for_step
from maniskill.fill.program_filler import step_request_args
from maniskill.library import SkillLibrary
from maniskill.perception.coloured_cloud import ColouredCloud
from maniskill.perception.keypoint_records import KeypointUnresolved, ResolvedKeypoint
from maniskill.perception.keypoint_resolver import KeypointResolver
from maniskill.perception.normal_constraint import NormalConstraint
from maniskill.plan.planner import Planner
from maniskill.plan.program import AtomicStep
from maniskill.resources import data_dir
from maniskill.sim.geom_cloud import sample_cloud
from maniskill.sim.objects.object_library import ObjectLibrary, load_object_library
from maniskill.sim.objects.object_spec import GROUPS
from maniskill.sim.scene_builder import BuiltScene, SceneInstance, build_scene
from maniskill.sim.scene_spec import find_scene, load_scene_spec

#: The targets of the keypoint resolver issue.
TARGET_ERROR_P50_MM = 3.0
TARGET_NORMAL_P50_DEG = 10.0
TARGET_STEP_P95_MS = 20.0
NORMAL_WITHIN_DEG = 10.0
WORST = 10


@dataclass(frozen=True)
class KeypointCase:
    """One resolved keypoint against its reference: error [mm], normal angle [deg]."""

    scene: str
    seed: int
    artifact: str
    object: str
    label: str
    description: str
    error_mm: float
    normal_deg: float | None
    fell_back: bool


@dataclass(frozen=True)
class GroundBenchResult:
    """What `msf bench ground` measured (see the module docstring)."""

    seeds: int
    artifacts: int
    pairs: int
    resolved: int
    refused: int
    with_fallback: int
    refusals: dict[str, int]
    keypoints: int
    fell_back: int
    fallback_rate: float | None
    compared: int
    missed: int
    undefined: dict[str, int]
    error_mm: dict[str, float | None]
    normal_deg: dict[str, float | None]
    normals_within_10deg: float | None
    time_ms: dict[str, float | None]
    per_label: dict[str, dict[str, Any]]
    per_object: dict[str, dict[str, Any]]
    not_covered: dict[str, str]
    unused_artifacts: list[str]
    worst: list[KeypointCase]
    targets: dict[str, dict[str, object]] = field(default_factory=dict)

    @property
    def met(self) -> bool:
        """Every target met."""
        return all(bool(t["met"]) for t in self.targets.values())

    def as_dict(self) -> dict[str, object]:
        """The result as plain data (for `--json`)."""
        return {**asdict(self), "met": self.met}


@dataclass
class _Tally:
    """What the pairs added up to."""

    pairs: int = 0
    resolved: int = 0
    with_fallback: int = 0
    keypoints: int = 0
    fell_back: int = 0
    missed: int = 0
    refusals: Counter[str] = field(default_factory=Counter)
    undefined: Counter[str] = field(default_factory=Counter)
    missed_by_object: Counter[str] = field(default_factory=Counter)
    cases: list[KeypointCase] = field(default_factory=list)
    seconds: list[float] = field(default_factory=list)


def artifact_uses(library: SkillLibrary) -> dict[str, list[tuple[str, AtomicStep]]]:
    """Each artifact file (`Skill/name.yaml`) → the (scene, step) pairs of the suites it is
    the filled contract of, the first step per scene."""
    planner = Planner(library)
    uses: dict[str, list[tuple[str, AtomicStep]]] = {}
    for task in load_suite_tasks():
        for step in planner.plan(task.instruction).atomic:
            obj, target = step_request_args(step)
            for ablation in FILLED_ABLATIONS:
                request = request_for_step(
                    library, step.skill, obj, meta=step.meta,
                    index=step.index if step.meta else None, target=target, mode=step.mode,
                    hints=step.hints, ablation=ablation)
                found = uses.setdefault(f"{step.skill}/{request.file_name()}", [])
                if all(scene != task.scene for scene, _ in found):
                    found.append((task.scene, step))
    return uses


def _percentiles(values: Iterable[float], scale: float = 1.0) -> dict[str, float | None]:
    ordered = sorted(values)
    if not ordered:
        return {"p50": None, "p95": None, "max": None}
    return {"p50": round(scale * float(np.percentile(ordered, 50)), 2),
            "p95": round(scale * float(np.percentile(ordered, 95)), 2),
            "max": round(scale * ordered[-1], 2)}


def _angle_deg(a: np.ndarray | None, b: np.ndarray) -> float | None:
    if a is None:
        return None
    cosine = float(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), -1.0, 1.0))
    return float(np.degrees(np.arccos(cosine)))


def _reason(error: KeypointUnresolved, obj: str) -> str:
    """A refusal's reason with its numbers taken out, so that layouts count together."""
    return f"{obj} {error.label}: " + re.sub(r"\d+(\.\d+)?", "N", error.why)


class _Pair:
    """One artifact on one layout: its references, the resolver's answer, the cases."""

    def __init__(self, scene: BuiltScene, seed: int, objects: ObjectLibrary, path: Path,
                 step: AtomicStep) -> None:
        self.scene, self.seed, self.objects, self.path, self.step = (
            scene, seed, objects, path, step)
        names = SceneObjects(scene.spec.name, {p.id: objects.get(p.object)
                                                for p in scene.spec.objects})
        self.instances: dict[str, SceneInstance] = {
            role: scene.instance(names.resolve(name))
            for role, name in (("held", step.held), ("target", step.target)) if name}
        contract = read_yaml(path)["spec"]["contract"]
        self.keypoints: Mapping[str, Mapping[str, str]] = contract["keypoints"]
        # Checked as the oracle grounder checks it: a candidate whose normal fails is passed
        # over for the next.
        self.constraint = NormalConstraint.from_contract(contract)

    def references(self, tally: _Tally) -> dict[str, tuple[ReferencePoint, bool]]:
        """Each keypoint's reference and whether its pair may be swapped; what cannot be
        defined is counted in `tally`."""
        rules, done = load_reference_rules(), dict[str, ReferencePoint]()
        out: dict[str, tuple[ReferencePoint, bool]] = {}
        for label, entry in self.keypoints.items():
            instance = self.instances.get(entry["role"])
            if instance is None:
                tally.undefined["no object in the step for its role (a lift's point)"] += 1
                continue
            rule = find_rule(rules, instance.object, label, entry.get("description", ""))
            try:
                if rule is None:
                    raise ReferenceUndefined(f"no reference written for {instance.object} "
                                             f"{label}")
                point = reference_point(self.scene, instance, self.objects.get(instance.object),
                                        rule, self.instances.get("target"), done)
            except ReferenceUndefined as error:
                tally.undefined[f"{instance.object}: {error.why}"] += 1
                continue
            done[label] = point
            out[label] = (point, rule.either_side)
        return out

    def resolve(self, resolver: KeypointResolver, clouds: Mapping[str, ColouredCloud],
                tally: _Tally) -> list[ResolvedKeypoint] | None:
        """The resolver's keypoints (timed), or None where it refused (counted)."""
        names = {r: [n] for r, n in (("held", self.step.held), ("target", self.step.target))
                 if n}
        started = time.perf_counter()
        try:
            resolved = resolver.resolve(self.keypoints, clouds, names, self.step.target,
                                        self.constraint)
        except KeypointUnresolved as error:
            held = self.instances.get("held") or self.instances["target"]
            tally.refusals[_reason(error, held.object)] += 1
            return None
        tally.seconds.append(time.perf_counter() - started)
        return resolved

    def case(self, resolved: ResolvedKeypoint, reference: ReferencePoint) -> KeypointCase:
        """The error of one keypoint against one reference."""
        label = resolved.keypoint.label
        entry = self.keypoints[label]
        error = float(np.linalg.norm(resolved.keypoint.position - reference.position))
        return KeypointCase(
            self.scene.spec.name, self.seed, self.path.name,
            self.instances[entry["role"]].object, label, entry.get("description", ""),
            round(1000.0 * error, 2), _angle_deg(resolved.keypoint.normal, reference.normal),
            resolved.evidence.fell_back)


def _compare(pair: _Pair, resolved: list[ResolvedKeypoint],
             references: dict[str, tuple[ReferencePoint, bool]]) -> list[KeypointCase]:
    """The cases of one pair; a grasp pair whose sides the description leaves open is taken
    in its better order."""
    by_label = {r.keypoint.label: r for r in resolved if r.keypoint.label in references}
    cases = {label: pair.case(r, references[label][0]) for label, r in by_label.items()}
    left, right = by_label.get("grasp_left"), by_label.get("grasp_right")
    if left and right and references["grasp_left"][1] and references["grasp_right"][1]:
        swapped = [pair.case(left, references["grasp_right"][0]),
                   pair.case(right, references["grasp_left"][0])]
        if sum(c.error_mm for c in swapped) < cases["grasp_left"].error_mm + \
                cases["grasp_right"].error_mm:
            cases["grasp_left"], cases["grasp_right"] = swapped
    return list(cases.values())


def _evaluate(pair: _Pair, resolver: KeypointResolver, tally: _Tally) -> None:
    tally.pairs += 1
    references = pair.references(tally)
    clouds = {role: sample_cloud(pair.scene, i) for role, i in pair.instances.items()}
    resolved = pair.resolve(resolver, clouds, tally)
    if resolved is None:
        tally.missed += len(references)
        for label in references:
            role = pair.keypoints[label]["role"]
            tally.missed_by_object[pair.instances[role].object] += 1
        return
    tally.resolved += 1
    tally.keypoints += len(resolved)
    tally.fell_back += sum(r.evidence.fell_back for r in resolved)
    tally.with_fallback += any(r.evidence.fell_back for r in resolved)
    tally.cases += _compare(pair, resolved, references)


def run_ground_bench(library: SkillLibrary, seeds: int = 3,
                     only: tuple[str, ...] | None = None,
                     progress: Callable[[str], None] | None = None,
                     filled: Path | None = None) -> GroundBenchResult:
    """Runs the benchmark (see the module docstring) at layout seeds 0..`seeds`-1; `only`:
    just the artifacts whose held (or, for a press, target) object is one of these library
    objects; `progress` is told each layout as it starts ("scene seed k (i/n)").

    Raises:
        SceneFileError, LayoutError: a shipped scene that cannot be built.
    """
    objects = load_object_library()
    filled = filled or data_dir("skills") / "filled"
    uses = artifact_uses(library)
    paths = sorted(filled.rglob("*.yaml"))
    keys = {p: f"{p.parent.name}/{p.name}" for p in paths}
    by_scene: dict[str, list[tuple[Path, AtomicStep]]] = {}
    for path in paths:
        for used_in, step in uses.get(keys[path], []):
            by_scene.setdefault(used_in, []).append((path, step))
    resolver, tally = KeypointResolver(), _Tally()
    chosen = set(artifacts_of(objects, by_scene, only))
    wanted = {name: [j for j in jobs if (name, j[0]) in chosen]
              for name, jobs in by_scene.items()}
    scenes = {name: jobs for name, jobs in wanted.items() if jobs}
    for number, scene_name in enumerate(scenes):
        spec = load_scene_spec(find_scene(scene_name), objects)
        for seed in range(seeds):
            if progress is not None:
                progress(f"{scene_name} seed {seed} ({number * seeds + seed + 1}/"
                         f"{len(scenes) * seeds})")
            scene = build_scene(spec, seed, objects)
            for path, step in scenes[scene_name]:
                _evaluate(_Pair(scene, seed, objects, path, step), resolver, tally)
    unused = sorted(keys[p] for p in paths if keys[p] not in uses)
    return _result(tally, seeds, len({p for _, p in chosen}), unused, objects, only)


def artifacts_of(objects: ObjectLibrary, by_scene: Mapping[str, list[tuple[Path, AtomicStep]]],
                 only: tuple[str, ...] | None) -> list[tuple[str, Path]]:
    """The (scene, artifact) jobs of `by_scene` whose acted-on object is in `only` (all
    without it)."""
    chosen = []
    for scene_name, jobs in by_scene.items():
        if only is None:
            chosen += [(scene_name, path) for path, _ in jobs]
            continue
        spec = load_scene_spec(find_scene(scene_name), objects)
        names = SceneObjects(scene_name, {p.id: objects.get(p.object) for p in spec.objects})
        ids = {p.id: p.object for p in spec.objects}
        chosen += [(scene_name, path) for path, step in jobs
                   if ids[names.resolve(step_request_args(step)[0])] in only]
    return chosen


def _result(tally: _Tally, seeds: int, artifacts: int, unused: list[str],
            objects: ObjectLibrary, only: tuple[str, ...] | None) -> GroundBenchResult:
    errors = [c.error_mm for c in tally.cases]
    angles = [c.normal_deg for c in tally.cases if c.normal_deg is not None]
    per_object: dict[str, dict[str, Any]] = {}
    for name in sorted({c.object for c in tally.cases} | set(tally.missed_by_object)):
        mine = [c.error_mm for c in tally.cases if c.object == name]
        per_object[name] = {"compared": len(mine), "missed": tally.missed_by_object[name],
                            "p50_mm": round(statistics.median(mine), 2) if mine else None}
    per_label = {label: {"compared": len(mine), **_percentiles(mine)}
                 for label in sorted({c.label for c in tally.cases})
                 for mine in [[c.error_mm for c in tally.cases if c.label == label]]}
    wanted = [n for n in objects.names if objects.get(n).group in GROUPS
              and (only is None or n in only)]
    not_covered = {n: next((why.split(": ", 1)[1] for why in tally.undefined
                            if why.startswith(f"{n}: ")), "no shipped keypoint compared")
                   for n in wanted if not per_object.get(n, {}).get("compared")}
    error = _percentiles(errors)
    grasps = _percentiles(c.error_mm for c in tally.cases if c.label.startswith("grasp_"))
    normal = _percentiles(angles)
    step_ms = _percentiles(tally.seconds, 1000.0)
    targets: dict[str, dict[str, object]] = {
        "error_p50_mm": {"target": TARGET_ERROR_P50_MM, "measured": error["p50"],
                         "met": error["p50"] is not None
                         and error["p50"] <= TARGET_ERROR_P50_MM},
        # Openings are met exactly on symmetric containers: the grasp contacts apart.
        "grasp_error_p50_mm": {"target": TARGET_ERROR_P50_MM, "measured": grasps["p50"],
                               "met": grasps["p50"] is not None
                               and grasps["p50"] <= TARGET_ERROR_P50_MM},
        "normal_p50_deg": {"target": TARGET_NORMAL_P50_DEG, "measured": normal["p50"],
                           "met": normal["p50"] is not None
                           and normal["p50"] <= TARGET_NORMAL_P50_DEG},
        "step_p95_ms": {"target": TARGET_STEP_P95_MS, "measured": step_ms["p95"],
                        "met": step_ms["p95"] is not None
                        and step_ms["p95"] <= TARGET_STEP_P95_MS},
    }
    return GroundBenchResult(
        seeds, artifacts, tally.pairs, tally.resolved, sum(tally.refusals.values()),
        tally.with_fallback, dict(tally.refusals.most_common()), tally.keypoints,
        tally.fell_back,
        round(tally.fell_back / tally.keypoints, 4) if tally.keypoints else None,
        len(tally.cases), tally.missed, dict(tally.undefined.most_common()), error, normal,
        round(sum(a <= NORMAL_WITHIN_DEG for a in angles) / len(angles), 4) if angles else None,
        step_ms, per_label, per_object, not_covered, unused,
        sorted(tally.cases, key=lambda c: -c.error_mm)[:WORST], targets)
