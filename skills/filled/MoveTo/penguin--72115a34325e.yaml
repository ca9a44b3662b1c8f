apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: penguin
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the penguin's top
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
  prompt_hash: sha256:3f4503e937d399236837dafc10967fbe85c33864d32b16e2ec6fc1eba4913d09
  cache_key: sha256:02e10650baaba8cdd9b42c7c68ca8b37694f5012c51cd4aabefac07dd6473262
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
