# The instructions of the paper's three evaluation suites (its section V), one per task,
# each with the scene it runs in (examples/scenes/). Object names are the scene's
# instance names with spaces. scripts/fill_paper_artifacts.py fills every atomic step
# of every instruction, with and without the meta-skill context (ablation a2), into
# skills/filled/, so that runs need no agent. An instance-transfer task names its object
# group: the group's trials take its instances in turn.
#
# `trials` is how `msf eval` samples each suite (the paper's counts): per group or per
# task; trial k uses layout seed first_seed + k for every method.
trials:
  instance_transfer: {per: group, count: 17}
  functional: {per: task, count: 17}
  long_horizon: {per: task, count: 10}
suites:
  instance_transfer:
    - {task: black_cup, scene: pick_place_bottle_cup, group: bottle_cup, instruction: "pick the black cup into the brown box"}
    - {task: white_mug, scene: pick_place_bottle_cup, group: bottle_cup, instruction: "pick the white mug by its handle into the brown box"}
    - {task: red_paper_cup, scene: pick_place_bottle_cup, group: bottle_cup, instruction: "pick the red paper cup into the brown box"}
    - {task: blue_water_bottle, scene: pick_place_bottle_cup, group: bottle_cup, instruction: "pick the blue water bottle into the brown box"}
    - {task: green_bottle, scene: pick_place_bottle_cup, group: bottle_cup, instruction: "pick the green bottle into the brown box"}
    - {task: red_bowl, scene: pick_place_bowl, group: bowl, instruction: "pick the red bowl into the brown box"}
    - {task: white_bowl, scene: pick_place_bowl, group: bowl, instruction: "pick the white bowl into the brown box"}
    - {task: green_bowl, scene: pick_place_bowl, group: bowl, instruction: "pick the green bowl into the brown box"}
    - {task: blue_bowl, scene: pick_place_bowl, group: bowl, instruction: "pick the blue bowl into the brown box"}
    - {task: black_usb_cable, scene: pick_place_cable_towel, group: cable_towel, instruction: "pick the black usb cable into the brown box"}
    - {task: red_rope, scene: pick_place_cable_towel, group: cable_towel, instruction: "pick the red rope into the brown box"}
    - {task: blue_towel, scene: pick_place_cable_towel, group: cable_towel, instruction: "pick the blue towel into the brown box"}
    - {task: orange_cone, scene: pick_place_cone, group: cone, instruction: "pick the orange cone into the brown box"}
    - {task: blue_cone, scene: pick_place_cone, group: cone, instruction: "pick the blue cone into the brown box"}
    - {task: yellow_cone, scene: pick_place_cone, group: cone, instruction: "pick the yellow cone into the brown box"}
    - {task: red_lego, scene: pick_place_lego, group: lego, instruction: "pick the red lego into the brown box"}
    - {task: yellow_lego, scene: pick_place_lego, group: lego, instruction: "pick the yellow lego into the brown box"}
    - {task: blue_lego, scene: pick_place_lego, group: lego, instruction: "pick the blue lego into the brown box"}
    - {task: lego_tower, scene: pick_place_lego, group: lego, instruction: "pick the lego tower by the yellow part into the brown box"}
    - {task: black_pen, scene: pick_place_pen, group: pen, instruction: "pick the black pen into the brown box"}
    - {task: blue_marker, scene: pick_place_pen, group: pen, instruction: "pick the blue marker into the brown box"}
    - {task: yellow_pencil, scene: pick_place_pen, group: pen, instruction: "pick the yellow pencil into the brown box"}
    - {task: allen_key, scene: pick_place_tool, group: tool, instruction: "pick the allen key into the brown box"}
    - {task: red_screwdriver, scene: pick_place_tool, group: tool, instruction: "pick the red screwdriver by the handle into the brown box"}
    - {task: yellow_screwdriver, scene: pick_place_tool, group: tool, instruction: "pick the yellow screwdriver by the handle into the brown box"}
    - {task: wrench, scene: pick_place_tool, group: tool, instruction: "pick the wrench by the handle into the brown box"}
    - {task: penguin, scene: pick_place_toy, group: toy, instruction: "pick the penguin by its head into the brown box"}
    - {task: rubber_duck, scene: pick_place_toy, group: toy, instruction: "pick the rubber duck by its head into the brown box"}
    - {task: teddy_bear, scene: pick_place_toy, group: toy, instruction: "pick the teddy bear by its head into the brown box"}
    - {task: grey_elephant, scene: pick_place_toy, group: toy, instruction: "pick the grey elephant by its head into the brown box"}
  functional:
    - {task: unscrew, scene: functional_unscrew, instruction: "unscrew the cap of the screw bottle"}
    - {task: pour, scene: functional_pour, instruction: "pour the bead cup into the brown box"}
    - {task: press, scene: functional_press, instruction: "press the push button"}
    - {task: fold, scene: functional_fold, instruction: "fold the towel's edge to the center"}
  long_horizon:
    - {task: six_objects, scene: long_horizon_six_objects, instruction: "pick the red lego, the black cup, the penguin, the black pen, the green bowl and the allen key into the brown box"}
    - {task: stack_cones, scene: long_horizon_stack_cones, instruction: "stack the blue cone on the orange cone, then stack the yellow cone on the blue cone"}
    - {task: task_c, scene: long_horizon_task_c, instruction: "Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, pick red bowl and place into box"}

# The paper's own results on the real robot (its Tables II-IV and the survival figure), as
# counts of its trials; `msf eval report` shows them in a column of their own, never mixed
# with ours. Methods: full (the paper's "Ours"), a1 (no contract), a2 (independent
# generation). Percentages in the paper are these counts over 17 (or 10).
paper:
  instance_transfer:
    bottle_cup:  {full: 16, a1: 13, a2: 15}
    pen:         {full: 15, a1: 12, a2: 15}
    cable_towel: {full: 16, a1: 16, a2: 13}
    bowl:        {full: 17, a1: 15, a2: 17}
    toy:         {full: 15, a1: 13, a2: 15}
    tool:        {full: 14, a1: 16, a2: 13}
    cone:        {full: 16, a1: 11, a2: 12}
    lego:        {full: 12, a1: 10, a2: 10}
  functional:
    unscrew: {full: 13, a1: 10, a2: 9}
    pour:    {full: 14, a1: 12, a2: 10}
    fold:    {full: 11, a1: 6, a2: 9}
    press:   {full: 13, a1: 12, a2: 13}
  long_horizon:
    six_objects: {full: 6, a1: 4, a2: 6}
    stack_cones: {full: 8, a1: 5, a2: 8}
    task_c:      {full: 5, a1: 2, a2: 1}
# Task C's survival after each of the paper's 11 steps (trials of 10 still going). Its
# steps map to our 9 calls: paper steps 1-6 are calls 0-5 (Pick, Place three times),
# steps 7-9 the Pour's atomic steps (Grasp, MoveTo, Rotate: call 6), steps 10-11 calls 7-8.
task_c_survival:
  steps: [Pick, Place, Pick, Place, Pick, Place, Grasp, MoveTo, Rotate, Pick, Place]
  full: [10, 10, 10, 9, 8, 8, 6, 6, 6, 5, 5]
  a2: [10, 10, 9, 9, 9, 8, 6, 5, 1, 1, 1]
  a1: [10, 8, 7, 7, 7, 7, 5, 5, 2, 2, 2]
