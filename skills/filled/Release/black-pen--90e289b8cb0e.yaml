apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black pen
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
  prompt_hash: sha256:ddcb916c7008a344d0082b43fd36ccea13851842f065c17d21af92d9d07f0dd2
  cache_key: sha256:299c733e3981ef0a1e4812f8a621a4f1fad117cc9b6cb414b1335ecafb02ce23
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
