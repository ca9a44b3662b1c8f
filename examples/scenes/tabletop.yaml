# The default scene — the paper's planner example ("pick red lego and place into black cup,
# then pour black cup into brown box") and a few distractors. The lego, the cup and the box
# stand where the README's `msf run` demonstration is the same on every machine; the
# distractors move with --seed. The suites' scenes (pick_place_*, functional_*,
# long_horizon_*) place their objects by seed alone.
apiVersion: maniskill/v1
kind: Scene
description: "the paper's planner example (red lego, black cup, brown box) with distractors"
tasks:
  - pick the red lego and place it into the black cup
  - pick the red lego and place it into the black cup, then pour the black cup into the brown box
objects:
  - object: red_lego
    position: [0.38, 0.02]
    yaw: 0
  - object: black_cup
    position: [0.46, 0.20]
  - object: brown_box
    position: [0.45, -0.22]
    yaw: 0
  - object: blue_bowl
  - object: penguin
  - object: yellow_pencil
success:
  - task: pick the red lego and place it into the black cup
    predicate: in_target
    object: red_lego
    target: black_cup
  - task: pick the red lego and place it into the black cup, then pour the black cup into the brown box
    predicate: sequence
    steps:
      - {predicate: in_target, object: red_lego, target: black_cup}
      - {predicate: in_target, object: red_lego, target: brown_box}
