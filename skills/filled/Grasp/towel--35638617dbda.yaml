apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: null
  kappa: null
  context:
    meta: Fold
    index: 1
    downstream:
    - MoveTo(held, fold held)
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
        offset: far
        tolerance: loose
      retract:
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:39dd854df11b5fc9cbc41ac3e56d4c3497318685728c825ba5c9071ff765c614
  cache_key: sha256:9228bf55d6991c0e868a6e21c0ae48264d0fdf22acf6d6b8d50f14b0fe78f9b7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
