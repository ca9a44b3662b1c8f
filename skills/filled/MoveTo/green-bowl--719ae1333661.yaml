apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: green bowl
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
        description: the centre of the green bowl's top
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
  prompt_hash: sha256:a0c4132e207ff71d9b9ad05d142d733e7e907f34314eb0679a5754275ce04e34
  cache_key: sha256:ffbc868b1d690fda4e006aadd3192aa7caf45c86818fbc9bd7106b5d481611d5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
