apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black usb cable
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints: {}
    normal:
      constraint: none
  template:
    stages:
      open:
        offset: null
        tolerance: moderate
      withdraw:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:198763719231b110c1a7118aa4fb4827a9ed2796b5eb0a80f5342305658386e1
  cache_key: sha256:e77f7492c4b6e8a2067461a0c92bfcf9233758e276100bbe17a6c778f2a29637
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
