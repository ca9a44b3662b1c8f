apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: allen key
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
  prompt_hash: sha256:f545f4bd4e18d7b326f09ad09811005ab7edcf2b1a536b9b505bc49bdc4e8440
  cache_key: sha256:40ef2fa56405aa98016487e31af7dab3b9194e83ff375760e6168d5ac84c5e09
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
