apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue marker
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:f5f3f94075372dcabbc5719e2603aabcb3e75917f620ca2db4d5f59e72ea1395
  cache_key: sha256:c3cd9767290257917740cb885f1920bc31e5b2d086d15885ad5df503d420102c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
