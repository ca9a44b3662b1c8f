apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black pen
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
        description: the centre of the black pen's opening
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
  prompt_hash: sha256:4caef33931bbc7b13d4b9b2750dc3b5bf823264b89583a75011610694b78b456
  cache_key: sha256:b41f244b64460f7b3466493c9ed48c2774a020253154f08a22b22d4bfe85ad6e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
