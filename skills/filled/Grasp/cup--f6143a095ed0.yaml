apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, @above target)
    - Rotate(held, @tilt target)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the cup's rim opposite grasp_left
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
  prompt_hash: sha256:e252ee7a2d85289e70e5c75f69b8f66fee18b95842aae3d26ce9f9f2c8986899
  cache_key: sha256:7c2787635485059a5a120711678165bdea9aba2e398421c6b902f8e75c9b7063
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
