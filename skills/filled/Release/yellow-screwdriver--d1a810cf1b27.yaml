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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:ebeac3072e99f139850cce61dbf852405fe65ab8c71b08c1406c77ec63a533e5
  cache_key: sha256:9f73e3c8df34be1f54f51da0c04fa7847bf30b06017190b51526a5eb7e0a4c87
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
