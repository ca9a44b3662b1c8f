apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: allen key
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the allen key's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:74309cbbddc20c82c32b1829dde5dab3a7b6f4e1ecc9221f6608235e8b3e4c4e
  cache_key: sha256:c8d7f24395f54cd62b34c905f958c601cbe74bdba4e795b84cf292c16a56523d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
