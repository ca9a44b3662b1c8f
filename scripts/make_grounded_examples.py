"""Writes the example grounded programs in examples/grounded/ (synthetic grounding of
shipped suite instructions, referencing the shipped artifacts in skills/filled/).

    .venv/bin/python scripts/make_grounded_examples.py
"""

from pathlib import Path

from maniskill.compile.grounded_program_io import write_grounded_program
from maniskill.dsl.loader import load_library
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.perception.synthetic_grounding import Cylinder, ground_program
from maniskill.plan.planner import plan_instruction
from maniskill.resources import data_dir

ROOT = Path(__file__).resolve().parents[1]

EXAMPLES = {
    "pick_red_lego.yaml": (
        "pick the red lego into the brown box",
        [
            Cylinder("red lego", 0.45, 0.20, 0.02, 0.04),
            Cylinder("brown box", 0.40, 0.0, 0.07, 0.08),
        ],
    ),
    "press_push_button.yaml": (
        "press the push button",
        [Cylinder("push button", 0.40, -0.10, 0.02, 0.03)],
    ),
}


def main() -> None:
    library = load_library([data_dir("skills"), data_dir("contracts")]).library
    for name, (instruction, cylinders) in EXAMPLES.items():
        program = plan_instruction(instruction, library)
        objects = {c.name: c for c in cylinders}
        steps, artifacts = ground_program(program, library, objects, OfflineAgent(),
                                          ROOT / "skills" / "filled")
        path = ROOT / "examples" / "grounded" / name
        write_grounded_program(path, steps, artifacts, {"instruction": instruction})
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
