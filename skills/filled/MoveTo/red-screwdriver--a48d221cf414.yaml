apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red screwdriver
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red screwdriver's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:3583ea7f01ea91a47e9bb5d0d0b97a662558a85c3e419e97f5d8f240487cdf84
  cache_key: sha256:1652109942bdda6c736635e4440179136a398c4badc315ca88689f6e714a860f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
