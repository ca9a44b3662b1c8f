apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: white bowl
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
        description: the centre of the white bowl's top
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
  prompt_hash: sha256:f6e5a88ef5182500b905cb1ea595c9658b31a5791590cf0b3a9e3cab5145eec6
  cache_key: sha256:5863d469d699243a54265cbf3e0ac5bfcc2c08b00130b961abcf6323ca87f2f2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
