apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: rubber duck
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
        description: a point on the left side of the rubber duck's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the rubber duck's head, opposite grasp_left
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
  prompt_hash: sha256:76764defc5f7cca2acfc5b13fe94b7af7a00fa7653efc668cda4160694aca098
  cache_key: sha256:3e33b2e41f4b3629ab5c3b98c831b108c091f58c0336aa06b0e08b9fffcc6255
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
