apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: rubber duck
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the rubber duck's opening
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
  prompt_hash: sha256:1b80d3dc7d7803e133473ac79127e03fad3289f14e7c366da3ae58f613407ee9
  cache_key: sha256:0e72e53679262d6d97796fcf772590645a5dfcd2d9c2ead3fbd7ba2ff44ea955
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
