apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow lego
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
  prompt_hash: sha256:1fde874696134fe211abcbde6846c209b9a3c52dd19bd1518760fb994a0f6014
  cache_key: sha256:5ce3b391a456d819ca86ca153f33b21d23b031fd7ba1e65d9ad77a8b8f20c621
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
