apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue bowl
  target: brown box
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
        description: the centre of the blue bowl's opening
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
  prompt_hash: sha256:ac05f397a5ccc71cf768e649e5ff262b5dd271bc3ee49a0ca302a0d879d2b319
  cache_key: sha256:d9f928a8f8c175eb9b8d3a97f94d524063755021d5c07144e8f82cbc81ab18a8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
