apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: allen key
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the allen key's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:cb1b896473e711f18f14f48d185d913948145bff18f90949fd85088e85f4b147
  cache_key: sha256:e16f02f4b69e4fb57c34bb48dbd793169c3ffa4a5c6e0d523d5c0f3b25720247
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
