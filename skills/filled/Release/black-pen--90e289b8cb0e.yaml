apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black pen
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
  schema_hash: sha256:7e9cf43be68ed9d4fdae299758add6eed8a3748bb34dd793f057a89d339b6bf5
  prompt_hash: sha256:b2d671c6d7b9df85f60d7a10476c4a9400008c5b021564f0ef0b4f800447e75f
  cache_key: sha256:8c65b315e5cf4672dfeee148fbdffe96e83f0ccf7ab8aa59ec4aefc50a473f3a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
