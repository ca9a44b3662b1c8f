apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black usb cable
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
        description: the centre of the black usb cable's opening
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
  prompt_hash: sha256:0017f2ecc2122f24d424ee810066c091f9bfa758172191fef07263e0d727def8
  cache_key: sha256:2bd722b3c8f99b302942bf4b8f21527c99d4d6ae74e87b97a2261288e3d3932e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
