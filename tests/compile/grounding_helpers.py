"""Grounded steps built from known object geometry: a test fixture, not a perception module."""

from typing import Any

import numpy as np

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.fill.fill_request import FillRequest, Kappa
from maniskill.fill.filler import request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary


def cylinder(
    name: str, x: float, y: float, radius: float, height: float, table: float = 0.75
) -> ObjectGeometry:
    """Points on a vertical cylinder standing on the table, and its dimensions."""
    angles = np.linspace(0.0, 2.0 * np.pi, 36, endpoint=False)
    heights = np.linspace(0.0, height, 8)
    ring = np.stack([x + radius * np.cos(angles), y + radius * np.sin(angles)], axis=1)
    points = np.array([[px, py, table + h] for h in heights for px, py in ring])
    dims = {
        "height": height,
        "length": 2 * radius,
        "width": 2 * radius,
        "depth": 2 * radius,
        "diameter": 2 * radius,
    }
    return ObjectGeometry(name, points, dims)


def open_box(name: str, x: float, y: float, size: tuple[float, float], height: float,
             table: float = 0.75) -> ObjectGeometry:
    """Points 5 mm apart on an open box's floor and four walls (no thickness), standing
    on the table centred at (x, y), `size` (x, y) across [m]."""
    half_x, half_y = size[0] / 2.0, size[1] / 2.0
    xs, ys = np.arange(-half_x, half_x + 1e-9, 0.005), np.arange(-half_y, half_y + 1e-9, 0.005)
    zs = np.arange(0.0, height + 1e-9, 0.005)
    floor = [(px, py, 0.0) for px in xs for py in ys]
    walls = ([(px, py, pz) for px in xs for py in (-half_y, half_y) for pz in zs]
             + [(px, py, pz) for px in (-half_x, half_x) for py in ys for pz in zs])
    points = np.array(floor + walls) + np.array([x, y, table])
    dims = {"height": height, "length": size[0], "width": size[1], "depth": size[1]}
    return ObjectGeometry(name, points, dims)


def side_grasp_request(library: SkillLibrary, name: str, meta: str = "Pick") -> FillRequest:
    """A Grasp of `name` that the offline agent takes from the side (horizontal normals): a
    medium box by its kappa, whose family grasps its side walls (shape_families.yaml)."""
    return request_for_step(library, "Grasp", name, meta=meta,
                            kappa=Kappa(rigidity="rigid", size="medium", shape="box"))


def spec_for(library: SkillLibrary, request: FillRequest) -> dict[str, Any]:
    """The FilledSkill spec the offline agent gives for `request`."""
    agent = OfflineAgent()
    skill = library.atomic[request.skill]
    seen = request.seen_by_agents()
    contract = agent.fill_contract(skill, seen).data
    template = agent.fill_skill(skill, contract, seen, library).data
    return {"contract": contract, "template": template}


def grounded(
    library: SkillLibrary,
    request: FillRequest,
    keypoints: list[GroundedKeypoint],
    held: ObjectGeometry | None,
    target: ObjectGeometry | None = None,
    index: int = 0,
) -> GroundedStep:
    """A GroundedStep for `request` with the given geometry."""
    return GroundedStep(
        index=index,
        skill=request.skill,
        mode=request.mode,
        artifact={"metadata": {"context": {"downstream": list(request.downstream)}},
                  "spec": spec_for(library, request)},
        artifact_hash="sha256:" + "0" * 64,
        keypoints=tuple(keypoints),
        held=held,
        target=target,
    )


def side_contacts(geometry: ObjectGeometry, height: float) -> list[GroundedKeypoint]:
    """Two opposite points on a cylinder's wall, left and right as the robot sees it."""
    centre = geometry.centroid
    radius = geometry.dimensions["diameter"] / 2.0
    z = geometry.points[:, 2].min() + height
    return [
        GroundedKeypoint("grasp_left", [centre[0], centre[1] + radius, z], [0.0, 1.0, 0.0]),
        GroundedKeypoint("grasp_right", [centre[0], centre[1] - radius, z], [0.0, -1.0, 0.0]),
    ]
