apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: yellow screwdriver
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
        description: a point on the left side of the yellow screwdriver's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the yellow screwdriver's handle, opposite grasp_left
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
  prompt_hash: sha256:2f3fce5811b6ec8323be33e9968d9a44167d5c34cc329f907f08be98ce963c36
  cache_key: sha256:eed255a7b46f428d857b4090c1976c6fb5da94e24c323287c69ecb942595e591
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
