apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: bead cup
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Pour
    index: 1
    downstream:
    - Rotate(held, tilt target)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the bead cup's opening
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
  prompt_hash: sha256:b929ad49b8d91568c16466bb23baf85a380ee724bf2c9f9e490fc531d3e08d68
  cache_key: sha256:11d72e7c5a518b72b258b1f2715d1e7f2e456f00af87605ecead1585c4769a11
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
