apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: yellow cone
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the yellow cone's opening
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
  prompt_hash: sha256:4651420c578bdbf03a8054b3153ff8941e8fbbea700fc097203e48636e70f249
  cache_key: sha256:793c8ec9f82bd5037733b453ffecf3cb1119ae794e25832a91e0ca638dca0b70
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
