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
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the cup's rim farthest from the robot, on its outer face
      grasp_right:
        role: held
        description: the point of the same rim section on the inner face, opposite grasp_left
    normal:
      constraint: range
      tolerance_deg: 20.0
      range_deg:
      - 25.0
      - 35.0
      reference: world_z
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
  prompt_hash: sha256:25ef25108500cb26abdb69277abdce57054fe2c7b28791afcb7b856194cb5ff8
  cache_key: sha256:0e73a0da1830ab38f055b6d996d902ee1e6ee02161ba008e588aaa4f56bf388d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - 'need Rotate.lip_pinch (rotate.skill:19) decided grasp_left, grasp_right, normal: Rotate tilts the object next: only a pinch of its rim leaning toward the lip lets the wrist tip it far enough to pour; a top-down rim grasp stops short, and a grasp across a wide body does not fit the opening.'
  - size medium; contract normal range
  warnings: []
