apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: stay
  kappa: null
  context:
    meta: Unscrew
    index: 0
    downstream:
    - Rotate(held, @turn)
    hints:
    - cap
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left edge of the screw bottle's cap's top, seen from the robot
      grasp_right:
        role: held
        description: the point on the right edge of the screw bottle's cap's top, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:c46237003fe22e63ec0dea4cf4e71ece92aa09c81cdd97792b77345bdd7db072
  cache_key: sha256:891d28014d02c795e74271323115b50e1ca4a24d8dbe58e67ac8e447171d9623
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - 'need Rotate.axial_grasp (rotate.skill:45) decided grasp_left, grasp_right, normal: Rotate turns the wrist next: only a top-down grasp of the part to turn lets the wrist turn about the part''s own axis without moving the arm.'
  - size medium; contract normal upright
  warnings: []
