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
  prompt_hash: sha256:2b2c3aaf9ec2a5d0d1f5502dec7dbbf0a4915d4209f356b12ddb090b734a2af3
  cache_key: sha256:cb7ead71f3d0835c791f7e5ef95de67798beb88fb5a4001cc0f2bf152a0506b1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
