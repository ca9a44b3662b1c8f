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
  ablation: none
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
  prompt_hash: sha256:e2e897dc829830f0b38ee03244d93f52d75434421968f7c608b44bd44d7d0dec
  cache_key: sha256:66306828c2c82b3a34376bac34e7a3217f9cbc68cdec37fc7da8a66426090009
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
