apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: rubber duck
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
        description: the centre of the rubber duck's top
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
  prompt_hash: sha256:96094456102f675770d54b68749a8e500e1856e680e6b91e62cf36f9d97b6f02
  cache_key: sha256:1ebad57679aab4b8634a8f4d017a1c3c435917a1d4c3da4fb1c9e2dd4af0ce2c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
