"""Single steps planned for one arm: which grasp twins and leans are worth trying next."""

import pytest

from maniskill.compile.grounded_step import GroundedKeypoint
from maniskill.compile.scene_check_records import SceneCheckOptions
from maniskill.compile.step_planner import StepPlanner
from maniskill.compile.template_instantiation import OTHER_LEAN, TemplateInstantiator
from maniskill.compile.trajectory_compiler import CompileOptions
from maniskill.exceptions import CompileError
from maniskill.fill.filler import request_for_step
from maniskill.library import SkillLibrary
from maniskill.robot.robot_model import RobotModel
from tests.compile.grounding_helpers import cylinder, grounded, side_contacts


@pytest.fixture(scope="module")
def planner(library: SkillLibrary, model: RobotModel) -> StepPlanner:
    return StepPlanner(library, model, TemplateInstantiator(library), CompileOptions(),
                       SceneCheckOptions(), 0)


def test_a_rim_pinch_with_no_twin_left_tries_its_other_lean_and_then_gives_up(
        library: SkillLibrary, planner: StepPlanner) -> None:
    held = cylinder("black cup", 0.45, 0.15, 0.045, 0.09)
    top = float(held.points[:, 2].max())
    rim = [GroundedKeypoint("grasp_left", [0.495, 0.15, top], [1.0, 0.0, 0.0]),
           GroundedKeypoint("grasp_right", [0.491, 0.15, top], [-1.0, 0.0, 0.0])]
    pour = grounded(library, request_for_step(library, "Grasp", "black cup", meta="Pour"),
                    rim, held)
    failed = CompileError("out of reach")
    # Both twins of the first lean tried (the last, twin 1, failed): the other lean's two.
    assert planner.twins_after(failed, [pour], "left", None, 1, []) == [
        OTHER_LEAN, OTHER_LEAN + 1]
    # The other lean's first failed with its twin queued: that twin; then nothing.
    assert planner.twins_after(failed, [pour], "left", None, OTHER_LEAN,
                               [OTHER_LEAN + 1]) == [OTHER_LEAN + 1]
    assert planner.twins_after(failed, [pour], "left", None, OTHER_LEAN + 1, []) == []
    # A grasp across the body has no other lean.
    pick = grounded(library, request_for_step(library, "Grasp", "black cup", meta="Pick"),
                    side_contacts(held, 0.045), held)
    assert planner.twins_after(failed, [pick], "left", None, 1, []) == []
