apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: stay
  kappa: null
  context:
    meta: Unscrew
    index: 0
    downstream:
    - Rotate(held, @turn)
    hints:
    - cap
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the screw bottle's cap, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the screw bottle's cap, opposite grasp_left
    normal:
      constraint: horizontal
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
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:8cc7edf690cb0e2942331a18f7c67f21b95247b2c92269ce1dc787eb434eb880
  cache_key: sha256:38ab66467d2a5a12beb4f5a963f0f70fca8969b8a8a6eae8139fb7d3f87d7d94
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
