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
  ablation: a2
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
  prompt_hash: sha256:4014390f3d4a20a6294b0debc912f263cf555edd13d47d61a530ea667825077f
  cache_key: sha256:19d9122a81020a1b5bb48d2bf53bc70f858c6f5925127372f040158fb9cf70a1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
