apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow cone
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:90334e0cfc0bfb57ddd014271c980f0265a6a4a6a76b41c42911cc765d336af4
  cache_key: sha256:32bf453261d77a33070f951fbd9de837a004e8ab47c2b5ff75847636661c5301
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
