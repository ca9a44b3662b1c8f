apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red rope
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:6e8d1a5e084966796132b5c85605f9d0fb64149ed93248c51f374199d90fbbdd
  cache_key: sha256:260efcfeaf5ee5e0f7ec3acb9691299ba80a2be9bbda721d7ee89ac5a2ec4c5f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
