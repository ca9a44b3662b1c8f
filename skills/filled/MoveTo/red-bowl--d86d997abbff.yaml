apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red bowl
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
  prompt_hash: sha256:334fa02218c28158afd955fe004c9ca7fe97d66de1c4d971788e999f88437dc1
  cache_key: sha256:110c7241afb2c3f14d575510d2974aa9cc6befce693113cb3705280d0b0884a4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
