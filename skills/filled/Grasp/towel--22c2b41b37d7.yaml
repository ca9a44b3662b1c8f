apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: lift
  kappa: null
  context:
    meta: Fold
    index: 1
    downstream:
    - MoveTo(held, @fold held)
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the top face of the towel at its edge nearest the robot
      grasp_right:
        role: held
        description: the point of the top face two finger-widths farther from the robot than grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: medium
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:bb35e7923df8bb6262f66cce58672025f7db18d1b79d243c71197860978028e7
  cache_key: sha256:984cc3e322dbef6941d730551fc1d5f2d4038f6d208d847b8e03f9f180bc0d59
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'need MoveTo.edge_pinch (moveto.skill:49) decided grasp_left, grasp_right, normal: MoveTo carries the grasped part over the object itself: the grasp must pinch the edge to be folded, not lift the whole object.'
  - size large; contract normal upright
  warnings: []
