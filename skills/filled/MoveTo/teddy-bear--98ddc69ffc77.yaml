apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: teddy bear
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the teddy bear's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:2d6098f02e13e9f4b0229f3c24f19de7f9b1f261d346a2f667921928832866b2
  cache_key: sha256:0e1e3fcf803c950dbd24e644d8e5f9ccaca81d3f9d2b5508305509001d0f8a6b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
