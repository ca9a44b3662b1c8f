# functional suite: unscrew (the paper's section V, 17 trials) — a bottle fixed to the table
# whose screw cap counts as unscrewed past 90 deg (one wrist turn, no regrasp)
apiVersion: maniskill/v1
kind: Scene
description: "functional suite: unscrew the screw bottle's cap"
tasks:
  - unscrew the cap of the screw bottle
objects:
  - object: screw_bottle
  - object: red_paper_cup
success:
- {task: unscrew the cap of the screw bottle, predicate: cap_turned, object: screw_bottle}
