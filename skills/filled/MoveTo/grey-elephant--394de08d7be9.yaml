apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: grey elephant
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
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the grey elephant's opening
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
  prompt_hash: sha256:1bbda1db657b0d415d2e2a211d82f0b77c62aeeb7c90bf18bf91b210f50ba5f4
  cache_key: sha256:52ab6885f5ac1d97de9da6cf38411c8d4b2a822b8b05d86842a147510da08152
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
