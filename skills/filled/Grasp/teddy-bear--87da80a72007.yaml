apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: teddy bear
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
  ablation: a2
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:a641d2ecc709c74e6cf3ac30b29802572556ccca7b7b8282aac140f01db75b3f
  cache_key: sha256:1c89c8e278cf96d0336536f7a46bc95516deee2722d0f0d1f57a8083af3f5895
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
