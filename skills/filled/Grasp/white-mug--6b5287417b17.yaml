apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: white mug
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
        description: a point on the left side of the white mug's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the white mug's handle, opposite grasp_left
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
  prompt_hash: sha256:2ae2d8e7ae6bfb517dbc6e33f669b5edf02e0023340464e790400d6df21d3dcd
  cache_key: sha256:d6a34659c52454f382688ea24d3cb5fecdb101f311c9b923a9ddc5e0cf1f174d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
