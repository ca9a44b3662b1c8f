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
  ablation: a2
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
  prompt_hash: sha256:99bc55d5b950fa12b5daf6dd8e63dfbff22b8cc6f1d74b1181c8f4273f036b9b
  cache_key: sha256:376cd33c0b1648c9a31f8c9f97b365ec16e08ee07413c1eaf50938c2f72392f6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
