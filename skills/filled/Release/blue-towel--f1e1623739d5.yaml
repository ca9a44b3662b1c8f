apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:2550653871071e39818b4abde3ad25868a21e9188d14eeb67e9101bb3f4718b4
  cache_key: sha256:09f6644846ea6db93e5c740dc5edadf4ce2287e392a828d11ece23a1e87f689a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
