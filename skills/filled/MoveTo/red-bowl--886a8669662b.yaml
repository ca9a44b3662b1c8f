apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red bowl
  target: box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red bowl's opening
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
  prompt_hash: sha256:5b6ddae4a497fab15c636a3a8a1e64d2ebaa010db2fbf45761669700697fce2c
  cache_key: sha256:fcda1d7c44e31f49a3050ace8b2a360e2af18cc0bd8d9497555879aa0b9997cb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
