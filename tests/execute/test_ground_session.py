"""What `msf ground` prints of a grounded step: its skill, mode and objects, each keypoint
in millimetres with its normal, and the grounder's notes."""

import numpy as np

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep, ObjectGeometry
from maniskill.execute.ground_session import describe_grounding
from maniskill.perception.grounder import Grounding

LEGO = ObjectGeometry("red_lego", np.zeros((3, 3)), {"height": 0.03})
CUP = ObjectGeometry("black_cup", np.zeros((3, 3)), {"height": 0.09})


def test_a_step_is_described_with_its_keypoints_in_mm_and_its_notes() -> None:
    step = GroundedStep(2, "MoveTo", "above", {}, "hash", (
        GroundedKeypoint("target_point", np.array([0.46, 0.2, 0.83994]),
                         np.array([-1e-17, 0.0, 1.0])),
        GroundedKeypoint("over", np.array([-0.0001, 0.0, 0.9]))), LEGO, CUP)
    lines = describe_grounding(Grounding(step, "oracle", ("target_point: the rim (952)",)))
    assert lines == [
        "step 2 MoveTo (above): held red_lego, target black_cup; grounder oracle",
        "  target_point  at (460.0, 200.0, 839.9) mm  normal (0.00, 0.00, 1.00)",
        "  over          at (-0.1, 0.0, 900.0) mm  normal none",
        "  note: target_point: the rim (952)",
    ]


def test_a_step_without_keypoints_says_so() -> None:
    step = GroundedStep(3, "Release", None, {}, "hash", (), LEGO, None)
    assert describe_grounding(Grounding(step, "oracle")) == [
        "step 3 Release: held red_lego; grounder oracle", "  no keypoints"]
