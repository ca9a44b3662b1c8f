apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: white mug
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the white mug's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the white mug's handle, opposite grasp_left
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
  prompt_hash: sha256:bcb96d15069d2cf811ae5f2fddc2b118d3e1901f82a25029a5f6515f2353f4d7
  cache_key: sha256:c53a25edea85fb7f22afd8f4fe3009443279e49959605a89d6337ff22d951eef
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
