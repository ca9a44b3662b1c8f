apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue water bottle
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the blue water bottle's body nearest the robot, at a third of its height
      grasp_right:
        role: held
        description: the point of the blue water bottle's body farthest from the robot, opposite grasp_left, at the same height
    normal:
      constraint: horizontal
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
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
  prompt_hash: sha256:34628c8e68079eb1fa83c2bc22ba4d64ecc67b6ca3af658338162f4663839023
  cache_key: sha256:ce854b27f5f935b62c7e4c6f8603913608548bcccd23f0c97fb5b7316d9751bd
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
