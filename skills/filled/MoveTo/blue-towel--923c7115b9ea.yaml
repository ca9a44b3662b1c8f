apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue towel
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
        description: the centre of the blue towel's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: far
        tolerance: loose
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: medium
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:ca749f0733de9017c8284adaf3392f884e6d42b9991427d7032fc360cef86f15
  cache_key: sha256:5980f66fef75de2c76f29ada36923a3e0c9f8fe138fba706bccd2e3b46ad872d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
