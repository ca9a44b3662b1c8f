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
  ablation: a2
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
  prompt_hash: sha256:c5d38227bcb41f4a731120a589b39c7dabe3a2cb0fbeeba2b28734879a344dcf
  cache_key: sha256:cf5cb272c2902e02e5e725a42cd2c76210cc8f20b1ec77c2b8bfceea06a7ea70
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''push button'': family button (name)'
  - size small; contract normal upright
  warnings: []
