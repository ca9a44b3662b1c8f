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
  ablation: a2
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
  prompt_hash: sha256:5b77d46e8f6fe9f07a80d01a51461a1d59f579efac064bb1b91cc28b415eed2d
  cache_key: sha256:f177683c17a44f6a61bcd9f11406e3a6606d0ea5bffc05f8a15fb81b7b0dddb0
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
