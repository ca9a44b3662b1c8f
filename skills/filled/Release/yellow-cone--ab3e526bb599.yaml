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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:7daf8a9d75f4434d894f9ea56b049037b087d36476ac40a0ba14f235673187ea
  cache_key: sha256:2be4f0d1527fc7ff88ef4769c76c842ebf7adb38b35b9aad56b9aa16c54b6388
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
