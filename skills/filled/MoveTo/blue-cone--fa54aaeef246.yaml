apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue cone
  target: orange cone
  mode: above
  kappa: null
  context:
    meta: Stack
    index: 2
    downstream:
    - Release(held)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the tip of the orange cone
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      set_down:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:71444009be317172a60a432ffb0d5ba8dea1cbdd5eb8ee8e9154319029749e2f
  cache_key: sha256:607375628e14adc354d77cd264d96ab935b3e741459b208845cd9210d67e8201
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
