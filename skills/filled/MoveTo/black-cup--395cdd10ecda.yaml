apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the black cup's top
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
  prompt_hash: sha256:94c27f2b8d3b386a8f14c3bfa159e4714005c568ea8cc7cb0399f3d1e6c0f004
  cache_key: sha256:adde15034c99cb93f722851ef916955d70cd1e7d08f2e43e763b6c915ec3219f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
