apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: yellow cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Stack
    index: 0
    downstream:
    - MoveTo(held, @lift)
    - MoveTo(held, @above target)
    - Release(held)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the yellow cone's wall nearest the robot, a quarter of the way down from its tip
      grasp_right:
        role: held
        description: the point of the wall farthest from the robot, opposite grasp_left, at the same height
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
  prompt_hash: sha256:f4722149e35f29707fdb6f0739b5f374db734b40bbc82b59b12aeb07d2792a74
  cache_key: sha256:129cba4004ef13abb60d3c3fd35d3b717a1160b5efd73424029ca1002787d048
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal upright
  warnings: []
