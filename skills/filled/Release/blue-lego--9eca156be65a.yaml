apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints: {}
    normal:
      constraint: none
  template:
    stages:
      open:
        offset: null
        tolerance: moderate
      withdraw:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:1dc5645ed809ca20a0a8fab2f008deb9da6045cb2585a384f83f247a3af29f38
  cache_key: sha256:dbb2cf86f423a1014ce416a0d071580a73c8decc3d98496ffd6ac05a034b311e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
