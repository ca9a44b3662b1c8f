apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: lift
  kappa: null
  context:
    meta: Fold
    index: 1
    downstream:
    - MoveTo(held, @fold held)
    hints:
    - edge
    - to the center
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the towel's edge, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the towel's edge, opposite grasp_left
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
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:d9d33a5f4ca70b50c3d4695ad766751569ff2a279f7d45c796e65e2b7acda43f
  cache_key: sha256:227c9f6f09a9d2e522efeac6f3edd6b5fe8a6ad67d125292c12a903f429bff79
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
