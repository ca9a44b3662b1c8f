apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: wrench
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the wrench's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the wrench's handle, opposite grasp_left
    normal:
      constraint: upright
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
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:d97f4564f8d524889941dc1faf4e22e7742cb2788727f29112d20a828e44c207
  cache_key: sha256:a8c0d13a7d1ccf3a58adb09eeedc5ddd22b88ce87aeffbc50d8c6ee40325d5e7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
