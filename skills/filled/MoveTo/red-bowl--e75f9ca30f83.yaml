apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red bowl
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red bowl's top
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
  prompt_hash: sha256:e626ee75e5ed816d2e89a16cb89fab80e4c3d4154c9142bf71a821ff5e7671b4
  cache_key: sha256:5c9ee13d062a990b21ad57f30b0e5b785e119da1fe4960641a0c6c4ba74d4315
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
