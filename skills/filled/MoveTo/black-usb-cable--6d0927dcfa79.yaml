apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black usb cable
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
        description: the centre of the black usb cable's top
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
  prompt_hash: sha256:453f0137a1ebd6b6aecbe7af90c24197911fbcf850260d136bfe1f311d096516
  cache_key: sha256:b50f75e16709ff4f511af0e7a74d8078382a2dbf9e15a399b4ae90d7585067bb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
