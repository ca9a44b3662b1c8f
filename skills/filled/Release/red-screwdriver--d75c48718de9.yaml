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
  prompt_hash: sha256:b11cc7264b5559d965b650a00d44eb22e18c0f3196f1ad414ecd709952028436
  cache_key: sha256:d7ab09a9ba477a6949c986d39bc7938235de11a437976f24dfcb26232398f4e4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
