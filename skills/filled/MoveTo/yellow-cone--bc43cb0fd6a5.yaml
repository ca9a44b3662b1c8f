apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: yellow cone
  target: blue cone
  mode: above
  kappa: null
  context:
    meta: Stack
    index: 2
    downstream:
    - Release(held)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the tip of the yellow cone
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
  prompt_hash: sha256:ebeafcf90b0211c3eafa76a35cf304883252392efee8f6917db19a0f53849dc4
  cache_key: sha256:315aaf19cc8ce3a3dd4d41cc3c4b29f95f6cfaf2c756e7f76ed153cd862f5fc1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
