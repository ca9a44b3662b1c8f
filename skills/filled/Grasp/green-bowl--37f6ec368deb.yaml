apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: green bowl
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
        description: a point on the green bowl's rim on the side nearest the robot, inner face
      grasp_right:
        role: held
        description: the point of the same rim section on the outer face, opposite grasp_left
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
  prompt_hash: sha256:eb9e80fe2c4854eab3b42eca8f5d434741ef0ec98263c188b90c01d52c7b79c1
  cache_key: sha256:dec2a7abcb35d98c51c76fbbf667b62777389f056eecaa40ed0c771d51b6138b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal upright
  warnings: []
