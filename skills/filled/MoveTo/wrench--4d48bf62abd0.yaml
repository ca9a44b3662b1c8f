apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: wrench
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the wrench's opening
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
  prompt_hash: sha256:8f1b233f7ff60072c940d69849eb14a37c71460dd889da4d11c8e5b7b9dfe042
  cache_key: sha256:5e8ce3c3637ec3b2a7f9f26c4a9369d167f61ecdd006c00def1734b038ed18ff
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
