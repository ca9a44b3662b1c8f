apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow lego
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:06ed23d1fab63315b160d5ad23022af513f34c6c39b84f3fbd8b850df4723cd4
  cache_key: sha256:269d39de69f2d2854cf2de886821946fd03f4292c25d1d0ef9d7f586693b3aca
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
