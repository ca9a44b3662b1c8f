apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: grey elephant
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the grey elephant's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the grey elephant's head, opposite grasp_left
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
  prompt_hash: sha256:5ff4b3207bdd2ddd7a835923bce95d73ff24663309e11ef92f9f58aeb2dc7a94
  cache_key: sha256:82d36ce316b32c466cd3e4b506971ba2a2be3fb7e21b8957e82cad054e4e68b4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
