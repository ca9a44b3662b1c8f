apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: teddy bear
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the teddy bear's opening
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
  prompt_hash: sha256:e3731c5e093bbaf2546225a275832ce08282f49f0c99a1cf0d497d9b5a7e12c7
  cache_key: sha256:a8321d4489e4088bc6534b0098fc771b99bb3d5d1e877d67f872fa639c0d362a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
