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
  ablation: a2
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
  prompt_hash: sha256:eb088ad4f52852cf2078ecc70b765fe184ef87936bb0497253e7a43cb34bd2ad
  cache_key: sha256:e1569712147e5d87f1e6debae6cec4353dd4ad0da97957d40afebe2f626d5b04
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
