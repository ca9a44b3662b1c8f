"""Object dimensions from points, as docs/dsl.md defines them."""

import numpy as np
import pytest

from maniskill.geometry.footprint_rectangle import footprint
from maniskill.perception.object_dimensions import object_dimensions


def test_a_turned_box_measures_its_sides() -> None:
    corners = np.array([[x, y, z] for x in (-0.05, 0.05) for y in (-0.02, 0.02)
                        for z in (0.75, 0.81)])
    angle = np.radians(30.0)
    turn = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0],
                     [0, 0, 1]])
    dims = object_dimensions(corners @ turn.T + [0.4, 0.1, 0.0])
    assert dims["height"] == pytest.approx(0.06)
    assert dims["length"] == pytest.approx(0.10) and dims["width"] == pytest.approx(0.04)
    short = footprint(corners @ turn.T).short_axis
    assert abs(float(np.dot(short, [-np.sin(angle), np.cos(angle)]))) == pytest.approx(1.0)
