apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:05f10396499f07d2ff08f8a4be8d282496d66aa795bc7f49b3a642f8c60bfb5a
  cache_key: sha256:de5b9d263132ee6ed41cd2de5a614c03731f7c95bf1a50b0aec2fbcf2d5813f4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
