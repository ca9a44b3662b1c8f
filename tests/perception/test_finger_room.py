"""Finger room: a finger coming down beside a contact meets nothing of the object above it."""

import numpy as np

from maniskill.perception.finger_room import finger_room, room_among


def _face(x: float, normal: tuple[float, float, float], z_top: float = 0.83
          ) -> tuple[np.ndarray, np.ndarray]:
    """A vertical face at x (normal along ±x), 12 mm wide in y, from z 0.77 to `z_top`,
    points 2 mm apart."""
    y, z = np.meshgrid(np.arange(-0.006, 0.0061, 0.002), np.arange(0.77, z_top + 1e-9, 0.002))
    points = np.column_stack([np.full(y.size, x), y.ravel(), z.ravel()])
    return points, np.tile(normal, (len(points), 1))


def _handle() -> tuple[np.ndarray, np.ndarray, slice, slice]:
    """A handle's outer bar (faces at x 0.40 and 0.408, up to z 0.822) and a top bar over
    the 20 mm gap between it and the mug's wall (x 0.38 .. 0.40, at z 0.82): the inner face
    (normal -x, toward the mug) lies under the top bar but for its top rows, level with it
    and just above; the outer face (+x) is free."""
    inner, inner_n = _face(0.400, (-1.0, 0.0, 0.0), z_top=0.822)
    outer, outer_n = _face(0.408, (1.0, 0.0, 0.0), z_top=0.822)
    x, y = np.meshgrid(np.arange(0.380, 0.3981, 0.002), np.arange(-0.006, 0.0061, 0.002))
    top = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 0.82)])
    points = np.vstack([inner, outer, top])
    normals = np.vstack([inner_n, outer_n, np.tile([0.0, 0.0, 1.0], (len(top), 1))])
    return points, normals, slice(0, len(inner)), slice(len(inner), len(inner) + len(outer))


def test_the_face_under_a_handles_top_bar_has_no_room_and_the_outer_face_has() -> None:
    points, normals, inner, outer = _handle()
    room = finger_room(points, points, normals)
    assert not room[inner].any()
    assert room[outer].all()


def test_the_top_rows_of_a_covered_face_go_with_their_face() -> None:
    # Nothing lies more than 2 mm over the inner face's top rows (z 0.818 .. 0.822, by
    # the top bar at 0.82), but a finger put there slides down into the loop: room is the
    # face's.
    points, normals, inner, _ = _handle()
    top_rows = points[inner][:, 2] > 0.817
    assert top_rows.sum() == 21
    over_the_gap = points[points[:, 0] < 0.3999]
    assert over_the_gap[:, 2].max() <= 0.818 + 0.002
    assert not finger_room(points, points, normals)[inner][top_rows].any()


def test_a_top_and_a_free_side_have_room() -> None:
    side, side_n = _face(0.3, (1.0, 0.0, 0.0))
    top = np.array([[0.29, 0.0, 0.831]])
    points = np.vstack([side, top])
    normals = np.vstack([side_n, [[0.0, 0.0, 1.0]]])
    assert finger_room(points, points, normals).all()
    assert finger_room(points, points[:0], normals[:0]).shape == (0,)


def _rim_contacts() -> tuple[np.ndarray, np.ndarray]:
    """Two contacts on a cup's outer face at z 0.836 (normal +x): one at y 0, one at
    y 0.06."""
    points = np.array([[0.34, 0.0, 0.836], [0.34, 0.06, 0.836]])
    return points, np.tile([1.0, 0.0, 0.0], (2, 1))


def test_a_brick_inside_the_cup_blocks_the_inner_finger_of_a_rim_pinch_only() -> None:
    # The brick's top (z 0.82) lies 16 mm under the contact, within the finger's 20 mm
    # reach and 5 mm margin; it stands 8 mm inside the wall from the first contact.
    points, normals = _rim_contacts()
    brick = np.array([[0.332, 0.0, 0.82], [0.325, 0.004, 0.80]])
    assert room_among(brick, points, normals, across_wall=True).tolist() == [False, True]
    # Without the finger across the wall, the outer finger's column is clear of it.
    assert room_among(brick, points, normals).tolist() == [True, True]


def test_what_lies_below_the_fingers_reach_or_aside_leaves_room() -> None:
    points, normals = _rim_contacts()
    below = np.array([[0.332, 0.0, 0.810]])  # 26 mm under the contact
    aside = np.array([[0.36, 0.03, 0.84]])  # 20 mm out and 30 mm along
    assert room_among(np.vstack([below, aside]), points, normals, across_wall=True).all()
    assert room_among(np.zeros((0, 3)), points, normals).all()
    assert room_among(below, points[:0], normals[:0]).shape == (0,)
