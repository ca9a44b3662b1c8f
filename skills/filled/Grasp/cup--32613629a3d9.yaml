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
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:e8abfc4c82d1c8a4ea326e3ea714ed88df0e66401944fffe70d716e617a55299
  cache_key: sha256:d47b626c5dccc19a8ee118889ca16ae3b83e5f02a597d694ead6266cff327bfe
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
