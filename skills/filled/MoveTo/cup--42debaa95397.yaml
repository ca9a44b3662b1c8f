apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: cup
  target: box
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
        description: the centre of the cup's opening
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
  prompt_hash: sha256:2967086b222fc1c5b5aad200fb3be069332a1da231078b6201a5b868c5ada0c2
  cache_key: sha256:80819a3b4352f5422559b56df8b022febf97055c9c733c9afa20ff8bc9e17b32
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
