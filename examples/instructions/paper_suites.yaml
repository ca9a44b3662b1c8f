# The instructions of the paper's three evaluation suites (its section V), one per task,
# each with the scene it runs in (examples/scenes/). Object names are the scene's
# instance names with spaces. scripts/fill_paper_artifacts.py fills every atomic step
# of every instruction, with and without the meta-skill context (ablation a2), into
# skills/filled/, so that runs need no agent.
suites:
  instance_transfer:
    - {task: black_cup, scene: pick_place_bottle_cup, instruction: "pick the black cup into the brown box"}
    - {task: white_mug, scene: pick_place_bottle_cup, instruction: "pick the white mug by its handle into the brown box"}
    - {task: red_paper_cup, scene: pick_place_bottle_cup, instruction: "pick the red paper cup into the brown box"}
    - {task: blue_water_bottle, scene: pick_place_bottle_cup, instruction: "pick the blue water bottle into the brown box"}
    - {task: green_bottle, scene: pick_place_bottle_cup, instruction: "pick the green bottle into the brown box"}
    - {task: red_bowl, scene: pick_place_bowl, instruction: "pick the red bowl into the brown box"}
    - {task: white_bowl, scene: pick_place_bowl, instruction: "pick the white bowl into the brown box"}
    - {task: green_bowl, scene: pick_place_bowl, instruction: "pick the green bowl into the brown box"}
    - {task: blue_bowl, scene: pick_place_bowl, instruction: "pick the blue bowl into the brown box"}
    - {task: black_usb_cable, scene: pick_place_cable_towel, instruction: "pick the black usb cable into the brown box"}
    - {task: red_rope, scene: pick_place_cable_towel, instruction: "pick the red rope into the brown box"}
    - {task: blue_towel, scene: pick_place_cable_towel, instruction: "pick the blue towel into the brown box"}
    - {task: orange_cone, scene: pick_place_cone, instruction: "pick the orange cone into the brown box"}
    - {task: blue_cone, scene: pick_place_cone, instruction: "pick the blue cone into the brown box"}
    - {task: yellow_cone, scene: pick_place_cone, instruction: "pick the yellow cone into the brown box"}
    - {task: red_lego, scene: pick_place_lego, instruction: "pick the red lego into the brown box"}
    - {task: yellow_lego, scene: pick_place_lego, instruction: "pick the yellow lego into the brown box"}
    - {task: blue_lego, scene: pick_place_lego, instruction: "pick the blue lego into the brown box"}
    - {task: lego_tower, scene: pick_place_lego, instruction: "pick the lego tower by the yellow part into the brown box"}
    - {task: black_pen, scene: pick_place_pen, instruction: "pick the black pen into the brown box"}
    - {task: blue_marker, scene: pick_place_pen, instruction: "pick the blue marker into the brown box"}
    - {task: yellow_pencil, scene: pick_place_pen, instruction: "pick the yellow pencil into the brown box"}
    - {task: allen_key, scene: pick_place_tool, instruction: "pick the allen key into the brown box"}
    - {task: red_screwdriver, scene: pick_place_tool, instruction: "pick the red screwdriver by the handle into the brown box"}
    - {task: yellow_screwdriver, scene: pick_place_tool, instruction: "pick the yellow screwdriver by the handle into the brown box"}
    - {task: wrench, scene: pick_place_tool, instruction: "pick the wrench by the handle into the brown box"}
    - {task: penguin, scene: pick_place_toy, instruction: "pick the penguin by its head into the brown box"}
    - {task: rubber_duck, scene: pick_place_toy, instruction: "pick the rubber duck by its head into the brown box"}
    - {task: teddy_bear, scene: pick_place_toy, instruction: "pick the teddy bear by its head into the brown box"}
    - {task: grey_elephant, scene: pick_place_toy, instruction: "pick the grey elephant by its head into the brown box"}
  functional:
    - {task: unscrew, scene: functional_unscrew, instruction: "unscrew the cap of the screw bottle"}
    - {task: pour, scene: functional_pour, instruction: "pour the bead cup into the brown box"}
    - {task: press, scene: functional_press, instruction: "press the push button"}
    - {task: fold, scene: functional_fold, instruction: "fold the towel's edge to the center"}
  long_horizon:
    - {task: six_objects, scene: long_horizon_six_objects, instruction: "pick the red lego, the black cup, the penguin, the black pen, the green bowl and the allen key into the brown box"}
    - {task: stack_cones, scene: long_horizon_stack_cones, instruction: "stack the blue cone on the orange cone, then stack the yellow cone on the blue cone"}
    - {task: task_c, scene: long_horizon_task_c, instruction: "Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, pick red bowl and place into box"}
