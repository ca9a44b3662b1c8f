"""The one conversion between optical camera frames (ROS) and MuJoCo camera frames.

An optical frame (REP-103 / OpenCV, used for every camera pose and intrinsic in this
project) has z forward (the viewing direction), x right and y down in the image. A
MuJoCo camera looks along its -z axis with x right and y up. The two frames share
their origin and differ by a half turn about x:

    R_mujoco = R_optical · diag(1, -1, -1)

The half turn is its own inverse, so the same function converts both ways. The model
generator calls it to write the MJCF `<camera>` orientations, and the MuJoCo adapter
calls it to report a camera's pose as its optical frame; nothing else converts.
"""

import numpy as np
from numpy.typing import NDArray

_HALF_TURN_ABOUT_X = np.diag([1.0, -1.0, -1.0])


def flip_optical_mujoco(rotation: NDArray[np.float64]) -> NDArray[np.float64]:
    """An optical-frame rotation as a MuJoCo camera rotation, or back (the same map).

    `rotation` is a 3x3 matrix whose columns are the camera axes in some parent frame;
    the result has the columns of the other convention (x kept, y and z negated).
    """
    flipped: NDArray[np.float64] = np.asarray(rotation, dtype=float) @ _HALF_TURN_ABOUT_X
    return flipped
