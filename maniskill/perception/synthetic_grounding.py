"""Synthetic grounding: cylinders on a table, and keypoints placed on them by label name and
normal class, for the example grounded programs (`scripts/make_grounded_examples.py`) and the
compiler's tests. No grounder uses it: grounders answer the contracts with the keypoint
resolver.

The cylinders are not perception (which reads only images): they are known because they
were made.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from maniskill.artifacts.hashing import content_hash
from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.fill.agent import Agent
from maniskill.fill.program_filler import fill_program
from maniskill.geometry.footprint_rectangle import footprint
from maniskill.library import SkillLibrary
from maniskill.plan.program import Program

Vector = NDArray[np.float64]

TABLE_Z = 0.75


@dataclass(frozen=True)
class Cylinder:
    """A vertical cylinder on the table: centre (x, y) [m], radius and height [m]."""

    name: str
    x: float
    y: float
    radius: float
    height: float

    def geometry(self) -> ObjectGeometry:
        """Points on its wall and top, and its dimensions."""
        angles = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)
        ring = np.stack([np.cos(angles), np.sin(angles)], axis=1) * self.radius
        wall = [
            [self.x + dx, self.y + dy, TABLE_Z + h]
            for h in np.linspace(0.0, self.height, 6)
            for dx, dy in ring
        ]
        top = [
            [self.x + dx * f, self.y + dy * f, TABLE_Z + self.height]
            for f in (0.33, 0.66)
            for dx, dy in ring
        ]
        d = 2 * self.radius
        dims = {"height": self.height, "length": d, "width": d, "depth": d, "diameter": d}
        return ObjectGeometry(self.name, np.array(wall + top), dims)

    @property
    def top(self) -> float:
        """Its top's height [m]."""
        return TABLE_Z + self.height


def _unit(v: Vector) -> Vector:
    return v / max(float(np.linalg.norm(v)), 1e-9)


#: A footprint whose width is at least this fraction of its length is taken as round.
ROUND = 0.9


def _closing_axis(body: ObjectGeometry) -> Vector:
    """The horizontal direction a top-down grasp closes along: across the object's narrow
    side, or, for a round footprint, across the line from the robot."""
    rectangle = footprint(body.points)
    if rectangle.width < ROUND * rectangle.length:
        return np.array(rectangle.short_axis)
    radial = _unit(body.centroid[:2])
    return np.array([-radial[1], radial[0]])


def _half_extent(body: ObjectGeometry, direction: Vector) -> float:
    """Half the extent [m] of the object's points along the xy `direction`."""
    return float(np.ptp(body.points[:, :2] @ direction)) / 2.0


def keypoints_for(
    contract: dict[str, Any], held: ObjectGeometry | None, target: ObjectGeometry | None
) -> list[GroundedKeypoint]:
    """The keypoints of a filled contract placed by label name and normal class alone, on
    cylinders whose descriptions nobody needs to read: grasp pairs
    across the object (level at mid-height for a horizontal normal, else near the top),
    a pivot on the held object's rim toward the target, every other label on the top's
    centre of its role's object."""
    constraint = contract["normal"]["constraint"]
    out: list[GroundedKeypoint] = []
    for label, entry in contract["keypoints"].items():
        body = held if entry["role"] == "held" else target
        if body is None:
            continue
        centre = body.centroid[:2]
        bottom = float(body.points[:, 2].min())
        height = body.dimensions["height"]
        up = np.array([0.0, 0.0, 1.0])
        if label in ("grasp_left", "grasp_right"):
            sign = 1.0 if label == "grasp_left" else -1.0
            if constraint == "horizontal":
                # The body's points nearest (left) and farthest (right) from the robot, at
                # mid-height, as the side-grasp contracts ask.
                radial = _unit(centre)
                z = bottom + height * 0.5
                side = np.array([*(centre - sign * _half_extent(body, radial) * radial), z])
                out.append(GroundedKeypoint(label, side, np.array([*(-sign * radial), 0.0])))
            else:
                axis = _closing_axis(body)
                z = body.top - min(0.005, height / 4)  # near the top: fingers clear the table
                contact = centre + sign * _half_extent(body, axis) * axis
                out.append(GroundedKeypoint(label, np.array([*contact, z])))
        elif label == "pivot" and target is not None and held is not None:
            toward = _unit(target.centroid[:2] - centre)
            rim = centre + _half_extent(body, toward) * toward
            out.append(GroundedKeypoint(label, np.array([*rim, body.top]), up))
        else:  # target_point, press_point, pivot without a target: the top's centre
            out.append(GroundedKeypoint(label, np.array([*centre, body.top]), up))
    return out


def ground_program(
    program: Program,
    library: SkillLibrary,
    objects: dict[str, Cylinder],
    agent: Agent,
    artifacts: Path,
) -> tuple[list[GroundedStep], list[Path]]:
    """Grounded steps (and their artifact files) for every atomic step of `program`.

    Raises:
        FillError: a step cannot be filled.
    """
    results = fill_program(program, library, agent, artifacts)
    steps: list[GroundedStep] = []
    for index, (atomic, result) in enumerate(zip(program.atomic, results, strict=True)):
        held = objects.get(atomic.held) if atomic.held else None
        target = objects.get(atomic.target) if atomic.target else None
        document = result.document
        keypoints = keypoints_for(
            document["spec"]["contract"],
            held.geometry() if held else None,
            target.geometry() if target else None,
        )
        others = tuple(c.geometry() for c in objects.values() if c is not held and c is not target)
        steps.append(
            GroundedStep(
                index=index,
                skill=atomic.skill,
                mode=atomic.mode,
                artifact=document,
                artifact_hash=content_hash(document),
                keypoints=tuple(keypoints),
                held=held.geometry() if held else None,
                target=target.geometry() if target else None,
                obstacles=others,
                table_height=TABLE_Z,
            )
        )
    return steps, [r.path for r in results]
