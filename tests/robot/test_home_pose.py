"""The home pose holds both grippers over the table, in view of every camera (Pinocchio FK)."""

import numpy as np
import pytest
from scipy.optimize import least_squares

from maniskill.robot import RobotModel

SIDES = {"left": 1.0, "right": -1.0}


def test_tcps_are_above_the_table_in_front(robot_model: RobotModel) -> None:
    workspace = robot_model.spec.workspace
    for side, sign in SIDES.items():
        tcp = robot_model.tcp_pose(None, side)
        expected = [workspace.in_front, sign * workspace.lateral,
                    workspace.table_height + workspace.above_table]
        np.testing.assert_allclose(tcp.position, expected, atol=0.005)
        # The approach axis (x of the tool frame) points straight down.
        assert tcp.rotation[:, 0] @ np.array([0.0, 0.0, -1.0]) > np.cos(np.radians(1.0))


def test_every_gripper_part_clears_the_table(robot_model: RobotModel) -> None:
    table = robot_model.spec.workspace.table_height
    poses = robot_model.frame_poses(None)
    pad = robot_model.spec.geometry.finger_pad
    for side in SIDES:
        for finger in (1, 2):
            pose = poses[f"{side}_gripper_finger_link{finger}"]
            tip = pose.apply(np.array([pad.end, 0.0, 0.0]))
            assert tip[2] > table + 0.1


def test_home_is_well_inside_the_limits(robot_model: RobotModel) -> None:
    margin = np.minimum(robot_model.home - robot_model.lower, robot_model.upper - robot_model.home)
    revolute = [i for i, n in enumerate(robot_model.joint_names) if "finger" not in n]
    assert margin[revolute].min() > 0.2


def test_home_opening(robot_model: RobotModel) -> None:
    for side in SIDES:
        gripper = robot_model.spec.gripper(side)
        q1, q2 = (robot_model.home[robot_model.index(j)] for j in gripper.fingers)
        assert gripper.opening(q1, q2) == pytest.approx(0.08)


def test_cameras_see_the_grippers(robot_model: RobotModel) -> None:
    for camera in robot_model.spec.cameras:
        pose = robot_model.camera_pose(None, camera.name)
        sides = SIDES if camera.name.startswith("head") else (camera.name.split("_")[1],)
        for side in sides:
            tcp = robot_model.tcp_pose(None, side).position
            point = pose.inverse().apply(tcp)
            u, v = camera.project(point)[0]
            assert point[2] > 0.05, (camera.name, side)
            assert 0.05 * camera.width < u < 0.95 * camera.width, (camera.name, side, u)
            assert 0.05 * camera.height < v < 0.95 * camera.height, (camera.name, side, v)


def _reach(model: RobotModel, side: str, target: np.ndarray) -> tuple[np.ndarray, float]:
    """Least squares on FK (a test aid, not the compiler's IK): the arm's joints that put the
    TCP at `target` pointing down, within the operating position limits."""
    indices = list(model.group_indices(f"{side}_arm"))
    bounds = np.array([model.operating_position_limits(model.joint_names[i]) for i in indices])

    def residual(x: np.ndarray) -> np.ndarray:
        q = model.home.copy()
        q[indices] = x
        tcp = model.tcp_pose(q, side)
        return np.concatenate([tcp.position - target, 0.1 * (tcp.rotation[:, 0] - [0, 0, -1])])

    solution = least_squares(residual, model.home[indices], bounds=(bounds[:, 0], bounds[:, 1]))
    return solution.x, float(np.linalg.norm(solution.fun[:3]))


def test_the_table_is_reachable_from_home(robot_model: RobotModel) -> None:
    """With the torso at home each arm reaches, pointing down, 2 cm over the table from
    x = 0.30 to 0.55 m on its own side and to x = 0.45 m on the middle line (robot.yaml)."""
    height = robot_model.spec.workspace.table_height + 0.02
    targets = [(x, y) for x in (0.30, 0.425, 0.55) for y in (0.1, 0.25, 0.4)]
    targets += [(0.30, 0.0), (0.45, 0.0)]
    for side, sign in SIDES.items():
        for x, y in targets:
            _, error = _reach(robot_model, side, np.array([x, sign * y, height]))
            assert error < 1e-3, (side, x, y, error)


def test_the_head_cameras_see_the_table_from_its_edge(robot_model: RobotModel) -> None:
    table = robot_model.spec.workspace.table_height
    corners = np.array([[x, y, table] for x in (0.33, 0.60) for y in (-0.3, 0.3)])
    for name in ("head_left", "head_right"):
        camera = robot_model.spec.camera(name)
        pixels = camera.project(robot_model.camera_pose(None, name).inverse().apply(corners))
        assert np.all((pixels >= 0) & (pixels <= [camera.width - 1, camera.height - 1])), name
