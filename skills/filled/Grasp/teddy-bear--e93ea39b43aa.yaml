apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: teddy bear
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the teddy bear's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the teddy bear's head, opposite grasp_left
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:43d6ce8ac5d74bb22d52d5d053c4a12f625a9ee4481bc42265b6d6da01dd4b8b
  cache_key: sha256:0cb32c5002a0f03892d5182191faee633076b855d529d09603d3d34d384278d8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
