apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red screwdriver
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
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the red screwdriver's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the red screwdriver's handle, opposite grasp_left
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
  prompt_hash: sha256:31fcd9db5d3384bed8a0b4c44ba8521c46d8cf6ed066bbcb99724330d9f9cdec
  cache_key: sha256:5e1bb2f75c9b7656de16b1581a6903c28874a3bb6b6809c2a0159ac8883e89e9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
