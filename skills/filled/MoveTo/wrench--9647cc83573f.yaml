apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: wrench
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
        description: the centre of the wrench's top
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
  prompt_hash: sha256:2ee1d09a12a29a0768bc7b35db3a8de58a9239f233614b815eacc65d0720b0a0
  cache_key: sha256:4c5eafae19cb5bb9e9f8be071e73d2fc64f0bc0202e5f1ec4bc985f98ce3088d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
