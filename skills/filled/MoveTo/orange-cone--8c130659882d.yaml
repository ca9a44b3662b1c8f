apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: orange cone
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
        description: the centre of the orange cone's opening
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
  prompt_hash: sha256:122dab7e1079202e5094ec85677a1097f4407d01b87d0706685927f48e912442
  cache_key: sha256:a30d5f286f94323951d3012c6b7a4d4e474d587630e932ad2669e9f4310b0993
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
