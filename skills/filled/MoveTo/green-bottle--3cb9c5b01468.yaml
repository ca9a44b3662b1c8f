apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: green bottle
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
        description: the centre of the green bottle's top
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
  prompt_hash: sha256:2726a544395f9b24e87fd8053479cb0ece5434e2b011c8ee850ddbf866b4268a
  cache_key: sha256:283b5ba7c5c2927613ccca5b56623cf08f203322db8e8d740072e3ddfa45c61a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
