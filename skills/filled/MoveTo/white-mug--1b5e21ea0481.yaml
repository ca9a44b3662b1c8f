apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: white mug
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the white mug's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:a668c396d737f24d1677c177d00ee302ac45d59d1c53ef06ad90a6e50a9b5905
  cache_key: sha256:319de1b39038f16de4fa2667a38bba86fd9f5f74f8090484e853399dcdc6cb33
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
