apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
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
  prompt_hash: sha256:3aacd462b9df630858b669bcfd8e57816ae088b73ff8cb05244d979131e20102
  cache_key: sha256:6f73bb7ffeb20a5c854a4384c3bf28ba3ac1354cea522b628dec306e44ede005
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
