apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - yellow part
  ablation: none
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
  schema_hash: sha256:8c22f704e4e808cb5518d18abcb9fa1de9217ada3c253503804c92419632c74b
  prompt_hash: sha256:5dd596cb7e75fcba725a18eadccf1d14925a3869e0ee5e072e9d79778c2cbcc2
  cache_key: sha256:da6a9a37a03657c4dea87d6279949abdd5d2b2e4d698c32c5305489f49ddca71
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
