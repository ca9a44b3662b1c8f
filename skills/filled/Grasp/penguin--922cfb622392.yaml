apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: penguin
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left of the penguin's body where it is widest
      grasp_right:
        role: held
        description: the point on the right of the body opposite grasp_left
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
  prompt_hash: sha256:502effe23fa0d12fa57d3f6de9be271aefe10c132ccb8e13d25f15b86185c72f
  cache_key: sha256:f38d4ab50e69b2b09e4fcf9ea65283eb62b424d780fa4577dab950a274c7b833
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
