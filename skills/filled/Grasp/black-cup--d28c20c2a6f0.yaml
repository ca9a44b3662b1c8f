apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the black cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the black cup's rim opposite grasp_left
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
  prompt_hash: sha256:fad4b9035e00869588ed33bf7e640a4ba3434782119bfd0f914e93e797ca8a47
  cache_key: sha256:e2d01c2fd28f7ae65ec8847d2320831811e16b55783c00264f4448b360658fe4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
