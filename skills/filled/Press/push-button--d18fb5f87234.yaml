apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: push button
  target: null
  mode: tap
  kappa: null
  context:
    meta: null
    index: null
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the push button's top face
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: close
        tolerance: moderate
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.005
            unit: m
      release_press:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:8dcc8d47878b75f0ebc1b39a4e47952c1c5ddffd592a36255c7c36ff9f5e0d60
  cache_key: sha256:f0e4248eea35ecbdd692fd18d4f81dbb01fa54f226c449b3e4dd667de3cf4e26
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''push button'': family button (name)'
  - size small; contract normal upright
  warnings: []
