apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue cone
  target: null
  mode: null
  kappa: null
  context:
    meta: Stack
    index: 3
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:5246efc13bee46ddf6c16c3526f788aad6561f20ea70eafc9cd85a43e35c18d0
  cache_key: sha256:bcb5f8dc426f596acd23ec52d50caaa5163b4be06bc6193eade35e64c1a3add1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
