apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: wrench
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
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the wrench's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the wrench's handle, opposite grasp_left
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:39187e4a67e19a4c5754997d0a734165262bdab220e0930733ebbdf13915f705
  cache_key: sha256:2b25ec2635c80e01b23e8ffb5b2e852807677326fdd7c3591c6dc0f0ce691553
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
