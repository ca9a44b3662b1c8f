apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: white bowl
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
        description: the centre of the white bowl's opening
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
  prompt_hash: sha256:b020eeb488ac544fa5561937b668a1b2c94c00ac8be3f8c0ef876ba93c9d3851
  cache_key: sha256:eb21783d89389b5e0a09934278fd618d2e803721b7e7f84e908d1faa86d75cd8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
