apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red paper cup
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
  ablation: a2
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:18342584a5cf820f43c970c6150b7b50995d7e97143952f401f2dc5cba7a1db0
  cache_key: sha256:f863e2221dec84af01ae5675dfacea5e0886f9ed8a8857035d788dca16aece12
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
