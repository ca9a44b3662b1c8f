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
  ablation: none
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
  prompt_hash: sha256:b09c92cdee974219e57ed526464d25c7b46242aba76f0ee93021c970f212954c
  cache_key: sha256:357fc367782636eed602890c05c1ac96203a28dfaf7e2709071e6b724a22b1ff
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
