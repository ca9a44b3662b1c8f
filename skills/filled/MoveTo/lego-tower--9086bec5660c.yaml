apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: lego tower
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - yellow part
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the lego tower's top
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
  prompt_hash: sha256:b1dfde39ed6608fc1d7c1f5b3cbbac9db7d1650cb6ca665fbebe31bb630ed035
  cache_key: sha256:4c3e9aa24d8be6138ad9412557ac880278c1c8a8c4bd7bdd9a7608f1ddfa40f1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
