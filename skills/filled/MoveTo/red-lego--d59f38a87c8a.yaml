apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red lego
  target: red bowl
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
        description: the centre of the red lego's opening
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
  prompt_hash: sha256:dc11d79f81143021be552bf233c47bc92df3d942555bcfdff00905a152349234
  cache_key: sha256:7fc7e6d2bd60891533560dd579c9c594e0cdc762febfb47b8b4b9d1cce38db8d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
