"""The force-limited gripper holds a 0.3 kg, 6 cm cylinder lifted 20 cm for 3 s by contact and
friction alone (no weld, no attachment constraint), slipping under 5 mm relative to the tool
centre. Run with `-s` to see the measured figures (docs/robot.md quotes them)."""

from dataclasses import dataclass

import mujoco
import numpy as np
import pytest

from maniskill.robot import RobotModel, RobotSpec, load_robot_spec
from maniskill.sim import ControlLoop, JointController, MujocoRobot
from tests.sim.motion_helpers import quintic, quintic_duration, solve_tcp

SIDE = "left"
MASS, RADIUS, HEIGHT = 0.3, 0.03, 0.08  # [kg, m, m]
TCP_ABOVE_TABLE = 0.048  # [m]: the pads span ±2 cm about the tcp; the palm stays above the top
LIFT, HOLD = 0.20, 3.0  # [m, s]


@dataclass(frozen=True)
class HoldResult:
    """What the hold measured: the final opening [m] and finger forces [N], the lift [m], and
    the object's largest displacement [m] relative to the tcp: while lifting (from where it was
    grasped), while holding (from where the lift ended) and in all (from where it was grasped)."""

    opening: float
    forces: tuple[float, float]
    lift: float
    slip_while_lifting: float
    slip_while_holding: float
    slip_total: float


def _world(spec: RobotSpec, grasp_tcp: np.ndarray) -> mujoco.MjModel:
    """The robot's MJCF with a table and a free cylinder standing on it under the tcp."""
    world = mujoco.MjSpec.from_file(str(spec.mjcf_path))
    table_height = spec.workspace.table_height
    table = world.worldbody.add_body(name="table", pos=[0.6, 0.0, table_height / 2])
    table.add_geom(name="table_top", type=mujoco.mjtGeom.mjGEOM_BOX,
                   size=[0.25, 0.5, table_height / 2], contype=1, conaffinity=1)
    centre = [grasp_tcp[0], grasp_tcp[1], table_height + HEIGHT / 2]
    body = world.worldbody.add_body(name="cylinder", pos=centre)
    body.add_freejoint(name="cylinder_free")
    across = MASS * (3 * RADIUS**2 + HEIGHT**2) / 12
    body.mass, body.ipos, body.explicitinertial = MASS, [0.0, 0.0, 0.0], True
    body.inertia = [across, across, MASS * RADIUS**2 / 2]
    body.add_geom(name="cylinder_geom", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                  size=[RADIUS, HEIGHT / 2, 0.0], friction=[1.0, 0.005, 0.0001],
                  contype=1, conaffinity=1)
    key = world.keys[0]
    key.qpos = [*key.qpos, *centre, 1.0, 0.0, 0.0, 0.0]
    return world.compile()


def _grasp_and_lift(spec: RobotSpec, model: RobotModel, force_cap: float | None = None
                    ) -> HoldResult:
    """Grasps, lifts and holds the cylinder; `force_cap` [N] overrides the fingers' cap."""
    home = model.configuration()
    tcp = model.tcp_pose(home, SIDE)
    target = tcp.position.copy()
    target[2] = spec.workspace.table_height + TCP_ABOVE_TABLE
    grasp = solve_tcp(model, home, SIDE, target, tcp.rotation)
    lifted = solve_tcp(model, grasp, SIDE, target + np.array([0.0, 0.0, LIFT]), tcp.rotation)
    world = _world(spec, target)
    if force_cap is not None:
        for finger in spec.gripper(SIDE).fingers:
            world.actuator_forcerange[world.actuator(f"{finger}_pos").id] = (-force_cap, force_cap)
    robot = MujocoRobot(world)
    robot.reset("home")
    robot.set_joint_positions(dict(zip(model.joint_names, grasp, strict=True)))
    controller = JointController(robot, spec)
    controller.hold()
    loop = ControlLoop(controller)
    tcp_frame = spec.gripper(SIDE).tcp.name

    def held() -> np.ndarray:
        position: np.ndarray = robot.frame_pose("cylinder", tcp_frame).position
        return position

    loop.run(0.2)
    assert controller.gripper_opening(SIDE) == pytest.approx(0.08, abs=1e-4)
    assert np.linalg.norm(held()) < 0.01  # standing between the open fingers
    controller.command_gripper(SIDE, 0.0)
    loop.run(0.6)
    grasped = held()
    floor = robot.frame_pose("cylinder").position[2]
    arm = spec.group(f"{SIDE}_arm")
    columns = list(model.group_indices(f"{SIDE}_arm"))
    start, goal = grasp[columns], lifted[columns]
    trajectory = quintic(arm, start, goal, quintic_duration(model, arm, start, goal))
    lifting: list[float] = []
    loop.execute(trajectory, settle=0.0,
                 observer=lambda lp: lifting.append(float(np.linalg.norm(held() - grasped))))
    raised = held()
    holding: list[float] = []
    total = list(lifting)

    def during_hold(lp: ControlLoop) -> None:
        holding.append(float(np.linalg.norm(held() - raised)))
        total.append(float(np.linalg.norm(held() - grasped)))

    loop.run(HOLD, during_hold)
    return HoldResult(
        opening=controller.gripper_opening(SIDE),
        forces=controller.finger_forces(SIDE),
        lift=float(robot.frame_pose("cylinder").position[2] - floor),
        slip_while_lifting=max(lifting),
        slip_while_holding=max(holding),
        slip_total=max(total),
    )


def test_the_world_holds_the_cylinder_by_friction_alone() -> None:
    spec = load_robot_spec()
    model = _world(spec, np.array([0.45, 0.2, 0.8]))
    assert model.neq == 2  # only the grippers' finger couplings
    for i in range(model.neq):
        assert model.eq_type[i] == mujoco.mjtEq.mjEQ_JOINT
        assert "finger" in model.joint(model.eq_obj1id[i]).name
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and model.opt.impratio >= 10
    pads = [model.geom(f"{SIDE}_gripper_finger_link{k}_pad") for k in (1, 2)]
    assert all(pad.condim[0] >= 4 and pad.friction[0] <= 1.5 for pad in pads)
    assert model.geom("cylinder_geom").friction[0] <= 1.5


def test_a_cylinder_is_held_lifted_without_slipping(robot_model: RobotModel) -> None:
    spec = robot_model.spec
    result = _grasp_and_lift(spec, robot_model)
    print(f"\ngripper hold ({MASS} kg, {2 * RADIUS * 100:.0f} cm cylinder): opening "
          f"{result.opening * 1e3:.1f} mm, finger forces {result.forces[0]:+.1f} / "
          f"{result.forces[1]:+.1f} N, lifted {result.lift * 100:.1f} cm; slip relative to the "
          f"tcp {result.slip_while_lifting * 1e3:.2f} mm while lifting, "
          f"{result.slip_while_holding * 1e3:.2f} mm over the {HOLD:.0f} s hold, "
          f"{result.slip_total * 1e3:.2f} mm in all")
    cap = spec.control.fingers.force
    assert result.opening == pytest.approx(2 * RADIUS, abs=0.003)  # on the cylinder, not shut
    assert result.forces == pytest.approx((-cap, cap), rel=0.01)  # squeezing at the cap
    assert result.lift == pytest.approx(LIFT, abs=0.005)
    assert result.slip_total < 0.005


def test_a_grip_below_the_friction_limit_lets_it_slip(robot_model: RobotModel) -> None:
    """The hold is friction: squeezing with less than m·g / (2·μ) = 1.2 N per finger
    (pad friction 1.2) the cylinder slides out of the fingers."""
    result = _grasp_and_lift(robot_model.spec, robot_model, force_cap=0.8)
    assert result.slip_total > 0.05
