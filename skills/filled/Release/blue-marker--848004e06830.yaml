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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:14b7bb1d03a84d5d39de77165416acbb852760bf12a6d486524faea674ad3743
  cache_key: sha256:a9cd4c5e61dc98c3778c67dc924040a7ccc2c51e8aa2eb1a8bd88fde2e1aa0c9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
