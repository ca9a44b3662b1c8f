apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: grey elephant
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:5a290f918dbfff6b0344344aae81c3a59119f0d837e1ad3e122c28fca0b75b06
  cache_key: sha256:3adbe6b9bce886affe395928909b807c1967634919bb8468bb6c3f505c20b20c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
