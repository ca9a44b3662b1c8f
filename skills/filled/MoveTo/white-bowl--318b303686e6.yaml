apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: white bowl
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the white bowl's top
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
      set_down:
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:4f71f1dd3a6d713e45e35c1f80b8421db4666472ed14a5b30eceb13d1f92741b
  cache_key: sha256:6ee03e878420279ea26264e16620fca477421260f9816396f390364b3c2d824d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
