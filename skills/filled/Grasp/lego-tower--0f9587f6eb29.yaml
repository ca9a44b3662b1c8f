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
  ablation: a2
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
  prompt_hash: sha256:900abd92e261415ae0190458c52ba5ec650c494ecec87686f4cfed5a99d8a69d
  cache_key: sha256:a7fc83d06a7ca99376ef2eb3b75956f9d2375b142f3cffeaa67ab5284da8753b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal upright
  warnings: []
