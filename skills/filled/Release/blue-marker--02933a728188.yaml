apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue marker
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
  prompt_hash: sha256:44f4c391d49d844116a30f8399f40a778111dfa4853ab8b0ddc6a5490c185b4f
  cache_key: sha256:c832b424e339a642646604cc0bdd01c8b9731ed0121d0b06c5bd36e188a2f229
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
