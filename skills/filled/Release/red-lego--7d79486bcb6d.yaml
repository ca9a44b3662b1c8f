apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red lego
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
  prompt_hash: sha256:1d858a7d1b15aa5198495f5568c08c327e27a8591c664739f341924595df9254
  cache_key: sha256:5f35ace0dbb4d87ba63623ea56a4587bb92c3444d67868bbf0d47523113ae973
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
