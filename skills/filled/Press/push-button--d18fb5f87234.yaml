apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: push button
  target: null
  mode: tap
  kappa: null
  context:
    meta: null
    index: null
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the push button's top face
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: close
        tolerance: moderate
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.004
            unit: m
      release_press:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:77febbe8bafd3c2b7576a391122037962eb753ad35d64a024cb47854f551d38c
  cache_key: sha256:443c2ec08db73c5cab599ca36237179a2d7b522b532bf4b06fa5a4b762bca8e6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''push button'': family button (name)'
  - size small; contract normal upright
  warnings: []
