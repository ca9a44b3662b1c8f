"""The trace of a run, step by step: enough to see why a run failed without running it
again (the grounding, pre- and post-condition values, artifact paths and hashes, the
trajectory summary, the tracking error, seconds per stage, tokens)."""

import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from maniskill.compile.grounded_step import GroundedKeypoint, ObjectGeometry
from maniskill.compile.program_compiler import CompiledStep
from maniskill.execute.run_failure import Stage
from maniskill.fill.filler import FillResult
from maniskill.perception.grounder import Grounding
from maniskill.plan.program import AtomicStep


def _rounded(values: Any, digits: int = 4) -> list[float]:
    return [round(float(v), digits) for v in np.asarray(values).ravel()]


def _keypoint(k: GroundedKeypoint) -> dict[str, object]:
    normal = None if k.normal is None else _rounded(k.normal)
    return {"label": k.label, "position_m": _rounded(k.position), "normal": normal}


def _geometry(g: ObjectGeometry | None) -> dict[str, object] | None:
    if g is None:
        return None
    return {"object": g.name, "points": len(g.points), "centroid_m": _rounded(g.centroid),
            "dimensions_m": {k: round(v, 4) for k, v in g.dimensions.items()}}


def grounding_summary(grounding: Grounding) -> dict[str, object]:
    """The grounding as the trace shows it."""
    step = grounding.step
    return {"grounder": grounding.grounder, "notes": list(grounding.notes),
            "keypoints": [_keypoint(k) for k in step.keypoints],
            "held": _geometry(step.held), "target": _geometry(step.target),
            "obstacles": [g.name for g in step.obstacles]}


def trajectory_summary(steps: list[CompiledStep]) -> dict[str, object]:
    """The compiled step (and any parking move before it) as the trace shows it."""
    own = steps[-1]
    trajectory = own.compiled.trajectory
    return {
        "arm": own.arm,
        "duration_s": round(trajectory.duration, 4),
        "samples": trajectory.sample_count,
        "stages": [w.stage for w in own.plan.waypoints],
        "gripper_events": [{"time_s": round(e.time, 4), "arm": e.arm, "action": e.action,
                            "opening_m": round(e.opening_m, 4)}
                           for e in trajectory.gripper_events],
        "parking": [{"arm": s.arm, "duration_s": round(s.compiled.trajectory.duration, 4)}
                    for s in steps[:-1]],
        "compile_s": round(sum(s.seconds for s in steps), 4),
    }


@dataclass
class StepTrace:
    """One step's trace, filled in as the step goes through its stages (a builder: the
    runtime is its only writer)."""

    index: int
    skill: str
    held: str | None
    target: str | None
    meta: str | None
    artifact: dict[str, object]
    grounding: dict[str, object] | None = None
    pre: list[dict[str, object]] = field(default_factory=list)
    trajectory: dict[str, object] | None = None
    execution: dict[str, object] | None = None
    post: list[dict[str, object]] = field(default_factory=list)
    state: dict[str, object] | None = None
    seconds: dict[str, float] = field(default_factory=dict)
    failure: dict[str, object] | None = None
    stage: str = "waiting"
    #: A later step of the run that failed and waits for the look after this one (why).
    deferred: dict[str, object] | None = None

    @classmethod
    def start(cls, index: int, atomic: AtomicStep, fill: FillResult) -> "StepTrace":
        """The trace of a step about to run, with its artifact."""
        from maniskill.artifacts.hashing import content_hash

        artifact: dict[str, object] = {"path": str(fill.path), "cache": fill.cache,
                                       "hash": content_hash(fill.document),
                                       "tokens": dict(fill.tokens)}
        return cls(index, atomic.skill, atomic.held, atomic.target, atomic.meta, artifact)

    @contextmanager
    def timed(self, stage: Stage) -> Iterator[None]:
        """Records the wall seconds spent in `stage` (also when it fails)."""
        self.stage = str(stage)
        started = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[str(stage)] = round(time.perf_counter() - started, 4)

    def as_dict(self) -> dict[str, object]:
        """For the trace file."""
        return {
            "index": self.index, "skill": self.skill, "held": self.held, "target": self.target,
            "meta": self.meta, "artifact": self.artifact, "grounding": self.grounding,
            "pre": self.pre, "trajectory": self.trajectory, "execution": self.execution,
            "post": self.post, "state": self.state, "seconds": self.seconds,
            "failure": self.failure, "deferred": self.deferred,
        }
