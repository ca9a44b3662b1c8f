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
  ablation: a2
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
  prompt_hash: sha256:db39aa484b93abdb85a67c4e3811e2ac0dc5dad61d793e73dcd51e137ff2cc15
  cache_key: sha256:34dfb83f651e07de1a8d2d9204fa15aa0f4e005d9671db3ac9ad187783738151
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
