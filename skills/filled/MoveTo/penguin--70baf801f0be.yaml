apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: penguin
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
        description: the centre of the penguin's opening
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
  prompt_hash: sha256:ef3f03537d6cc1134ca1bcea37f6d51e4515630e4383dbd0ec454494c516adf8
  cache_key: sha256:bab55b1c32714552a670d94d568d42ef6e8d4c66a73239d321aabe7b478fc58b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
