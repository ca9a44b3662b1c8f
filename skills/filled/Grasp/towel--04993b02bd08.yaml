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
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the towel's edge, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the towel's edge, opposite grasp_left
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
  prompt_hash: sha256:11d0b00dda922b387f264a8990d4f7406149d7f01f9eccf7d41f999930aa37cb
  cache_key: sha256:8882160c833907d9df6a7f3e72b3cc3bde4a9de655128a4ebd5580e8a2f6c46f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
