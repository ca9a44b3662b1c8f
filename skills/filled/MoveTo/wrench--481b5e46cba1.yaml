apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: wrench
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the wrench's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:8bb4ff4dc7a059d2c116feacdf9ff04cb141ee9a10762eb5011ee24daf36020b
  cache_key: sha256:4c323a3268a9c2e6be7048c11038c6eb6a7de10acf6154c8c6631175c5e5e71f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
