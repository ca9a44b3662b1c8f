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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:51c69d364a42203b1b08876a93bfc995cd29821557825165a2ae66e32383d039
  cache_key: sha256:bd3504b65b69c0845e96a7e3415d350831ed7beed0640c412e7be66cf9cb7ee7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
