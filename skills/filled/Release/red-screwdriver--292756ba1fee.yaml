apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:6e68ce7ba8724a37024df0ea1f71c6f901e67adafb52080c67316ec6c032dfdf
  cache_key: sha256:472357ed916633fc2ecb66889b9f9df77fb146d5adfe5ecddbf73a19fa0f2849
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
