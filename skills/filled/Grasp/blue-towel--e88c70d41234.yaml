apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue towel
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the top face of the blue towel one finger-width in from its edge nearest the robot
      grasp_right:
        role: held
        description: the point under grasp_left on the same fold of cloth, at the edge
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
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:3f80937b00b66d00fb47acc9b6512587993e42233f29d683950ebdccd924884a
  cache_key: sha256:a3b693ccb62b4d99dde9c12f1e55bd684f98c8a74ab9a2ef6a243697b741e3af
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
