apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: lego tower
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - yellow part
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the lego tower's opening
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
  prompt_hash: sha256:4334730efcc6a5ca7007c2fee9defa0e5852d90a8c86b8d5ed3da54c14d93b73
  cache_key: sha256:71b40dbe3d5df00856846266e44d6af5dbe076a8a69a1b8721a72c3b7451a56b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
