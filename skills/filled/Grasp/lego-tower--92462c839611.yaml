apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: lego tower
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - yellow part
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the lego tower's yellow part, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the lego tower's yellow part, opposite grasp_left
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
  prompt_hash: sha256:713771a1ba5d420c4d21d8113d88fe836744da0d43fdc038f5387402589328d7
  cache_key: sha256:7d4cfc929d2e73bb744efe639fa0df213a1e3753475ce0af7b0f63eb4d603691
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal upright
  warnings: []
